cmake_minimum_required(VERSION 3.25)
project(edflow_vp VERSION 0.1.0 LANGUAGES CXX)

# C++20 for the project; Debian's SystemC 2.3.4 is built for C++17, so its
# API-version symbol must be pinned or linking fails (DESIGN.md, Conventions).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(tomlplusplus REQUIRED)

# One interface target carries the SystemC settings everyone needs.
add_library(edflow_systemc INTERFACE)
target_link_libraries(edflow_systemc INTERFACE PkgConfig::SYSTEMC)
target_compile_definitions(edflow_systemc INTERFACE SC_CPLUSPLUS=201703L
                           SC_INCLUDE_DYNAMIC_PROCESSES)

add_library(edflow_warnings INTERFACE)
target_compile_options(edflow_warnings INTERFACE -Wall -Wextra -Wshadow)

# Where the shared recordings and golden outputs live (tests read them there).
set(EDFLOW_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with data/ and golden/ (real recordings, as-built outputs)")
get_filename_component(EDFLOW_SHARED_DIR "${EDFLOW_SHARED_DIR}" ABSOLUTE)

include_directories(${CMAKE_SOURCE_DIR})
enable_testing()
include(fuzz/sanitize.cmake)

# Each folder has one job and its own CMakeLists.txt; libraries first.
foreach(dir common io reference synth metrics sim models power retime platforms firmware apps bench tests fuzz)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
