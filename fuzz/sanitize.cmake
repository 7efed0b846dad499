# Sanitizer builds (docs/fuzzing.md), each in a build folder of its own,
# set before any target so that every library is instrumented alike:
#   EDFLOW_SANITIZE=ON  ASan + UBSan on every target (g++ or clang): the tests;
#   EDFLOW_FUZZ=ON      that, plus libFuzzer's coverage, and the targets in
#                       fuzz/ (clang only: libFuzzer is clang's).
option(EDFLOW_SANITIZE "build every target with ASan and UBSan" OFF)
option(EDFLOW_FUZZ "build the libFuzzer targets of fuzz/ (clang; implies EDFLOW_SANITIZE)" OFF)

if(EDFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EDFLOW_FUZZ needs clang (libFuzzer): configure a separate build folder "
                        "with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(EDFLOW_SANITIZE ON)
  # -fsized-deallocation: g++'s default, which sim/stats.cpp relies on; clang 14 needs it asked.
  add_compile_options(-fsanitize=fuzzer-no-link $<$<COMPILE_LANGUAGE:CXX>:-fsized-deallocation>)
endif()

if(EDFLOW_SANITIZE)
  # Any undefined behaviour stops the program, so a test or a fuzzer fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
