edflow_add_test(test_memory SOURCES test_bram18k.cpp test_bram_bank.cpp test_slice_memory.cpp
                test_efast_sae_memory.cpp
                LIBS edflow_models)
