find_package(ZLIB REQUIRED)
edflow_add_test(metrics_accuracy_test SOURCES accuracy_test.cpp LIBS edflow_metrics)
edflow_add_test(metrics_slice_clock_test SOURCES slice_clock_test.cpp LIBS edflow_metrics ZLIB::ZLIB)
edflow_add_test(metrics_efast_test SOURCES efast_test.cpp LIBS edflow_metrics)
