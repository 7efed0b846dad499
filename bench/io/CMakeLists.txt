# Reader throughput on large generated files: build-io/bench/io_readers.
edflow_add_bench(io_readers SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_readers.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/bench_files.cpp LIBS edflow_io fmt::fmt)
pkg_check_modules(EDFLOW_HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_link_libraries(io_readers PRIVATE PkgConfig::EDFLOW_HDF5)
