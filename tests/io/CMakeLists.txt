# Event I/O tests: real recordings from the shared folder, crafted bad files
# in temporary directories, and round trips through every writer.
file(GLOB io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${io_test_sources})
  get_filename_component(stem ${src} NAME_WE)
  edflow_add_test(io_${stem} SOURCES ${src} ${CMAKE_CURRENT_SOURCE_DIR}/io_test_util.cpp LIBS edflow_io fmt::fmt)
endforeach()
# The AEDAT 4.0 tests craft packets with the generated flatbuffer builder.
if(TARGET io_test_aedat4)
  find_package(FlatBuffers REQUIRED)
  pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
  pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
  target_link_libraries(io_test_aedat4 PRIVATE flatbuffers::flatbuffers PkgConfig::LZ4 PkgConfig::ZSTD)
endif()
# The HDF5 tests write their files with the HDF5 C library.
foreach(t io_test_hdf5 io_test_hdf5_hostile)
  if(TARGET ${t})
    pkg_check_modules(EDFLOW_HDF5 REQUIRED IMPORTED_TARGET hdf5)
    target_link_libraries(${t} PRIVATE PkgConfig::EDFLOW_HDF5)
  endif()
endforeach()
# The commands' answer to an input with no event or cut short.
if(TARGET edflow-vp)
  add_test(NAME io_short_input_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/short_input_commands.sh $<TARGET_FILE:edflow-vp> ${EDFLOW_SHARED_DIR})
endif()
