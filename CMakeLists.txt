cmake_minimum_required(VERSION 3.25)
project(toile VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TOILE_WERROR "Treat warnings as errors" ON)
option(TOILE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOILE_BUILD_TESTS "Build the unit tests" ON)
option(TOILE_BUILD_BENCH "Build the benchmarks" ON)
option(TOILE_BUILD_STUDIO "Build the desktop app (Qt 6)" ON)
option(TOILE_FUZZ "Build the libFuzzer targets (clang; tests/fuzz)" OFF)

add_library(toile_warnings INTERFACE)
target_compile_options(toile_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wfloat-conversion)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s string
# operations at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(toile_warnings INTERFACE -Wno-restrict)
endif()
if(TOILE_WERROR)
  target_compile_options(toile_warnings INTERFACE -Werror)
endif()

if(TOILE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer targets (tests/fuzz) need every library built with
# libFuzzer's coverage instrumentation; the targets alone link libFuzzer.
if(TOILE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TOILE_FUZZ needs clang (libFuzzer): use the asan preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/Dependencies.cmake)
include(cmake/ToileModule.cmake)

add_subdirectory(src/toile)
add_subdirectory(src/cli)
if(TOILE_BUILD_STUDIO)
  add_subdirectory(src/studio)
endif()

if(TOILE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOILE_BUILD_TESTS OR TOILE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TOILE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
