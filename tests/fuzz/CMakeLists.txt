# The readers' fuzz entries (fuzz_entries.cpp), replayed over the inputs in
# regressions/ by fuzz_regression_tests in every test build; with
# TOILE_FUZZ (the `asan` preset, clang), one libFuzzer target per entry and
# the seed writer (scripts/fuzz runs them: `make fuzz`, and `make test` for
# 10 s each).
add_library(toile_fuzz_entries STATIC fuzz_entries.cpp)
target_include_directories(toile_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toile_fuzz_entries PUBLIC toile_cli PRIVATE toile_warnings)

if(TOILE_FUZZ)
  foreach(entry mapping_xml cloth pattern_json garmentcode dxf mesh image cli_args)
    add_executable(fuzz_${entry} fuzz_target.cpp)
    target_compile_definitions(fuzz_${entry} PRIVATE TOILE_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${entry} PRIVATE toile_fuzz_entries toile_warnings)
    target_link_options(fuzz_${entry} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_executable(fuzz_seeds fuzz_seeds.cpp)
  target_link_libraries(fuzz_seeds PRIVATE toile_fuzz_entries toile_warnings)
endif()

if(TOILE_BUILD_TESTS)
  add_executable(fuzz_messages fuzz_messages.cpp)
  target_link_libraries(fuzz_messages PRIVATE toile_fuzz_entries toile_warnings)
  target_compile_definitions(fuzz_messages PRIVATE TOILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
