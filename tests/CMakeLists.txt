find_package(GTest REQUIRED)
# The checks of the codebase itself (layering/, units/) are Python scripts.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)

# Real third-party data beside the project (../shared/data); tests that need
# it skip with a message when it is absent.
set(TOILE_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")

# toile_module_test(NAME LIBRARIES lib... SOURCES file... [LABELS label...]):
# a test program that links only the libraries it names. The sanitizer run
# of `make test` leaves out the tests labelled `slow`, so the sanitizer build
# does not build them either.
function(toile_module_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES;SOURCES;LABELS")
  if(TOILE_SANITIZE AND "slow" IN_LIST arg_LABELS)
    return()
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} toile_warnings GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TOILE_SHARED_DATA="${TOILE_SHARED_DATA}"
    TOILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TOILE_CLI="$<TARGET_FILE:toile>")
  if(TOILE_SANITIZE)
    toile_sharded_test(${name} "${arg_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${arg_LABELS}")
  endif()
endfunction()

# toile_sharded_test(NAME LABELS): under the sanitizers a test program runs
# whole, as two CTest tests that each run half of its tests (GoogleTest's
# shards), so that its tests share what they build once (the default avatar,
# a body and its collider: seconds apiece under ASan) instead of each test
# building it again in a process of its own; --gtest_brief prints the
# failures only. (The dev build registers every test on its own.)
set(TOILE_SANITIZER_SHARDS 2)
function(toile_sharded_test name labels)
  math(EXPR last "${TOILE_SANITIZER_SHARDS} - 1")
  foreach(shard RANGE ${last})
    add_test(NAME ${name}.shard${shard} COMMAND ${name} --gtest_brief=1)
    set_tests_properties(${name}.shard${shard} PROPERTIES LABELS "${labels}" TIMEOUT 1200
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${TOILE_SANITIZER_SHARDS};GTEST_SHARD_INDEX=${shard}")
  endforeach()
endfunction()

toile_module_test(image_tests LIBRARIES toile_image
                  SOURCES image/hsi_test.cpp image/image_io_test.cpp image/shading_test.cpp)
toile_module_test(warp_tests LIBRARIES toile_warp
                  SOURCES warp/control_mesh_test.cpp warp/curve_test.cpp
                          warp/inverse_bilinear_test.cpp warp/two_pass_test.cpp)
toile_module_test(mapping_tests LIBRARIES toile_mapping
                  SOURCES mapping/region_test.cpp mapping/fabric_test.cpp
                          mapping/mapper_test.cpp mapping/document_test.cpp)
toile_module_test(cli_tests LIBRARIES toile_cli
                  SOURCES cli/cli_test.cpp cli/catalog_cli_test.cpp cli/cli_outputs_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/pattern/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/mesh/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/collide/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/avatar/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/drape/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/catalog/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/faults/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/layering/tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/units/tests.cmake)
add_dependencies(cli_tests toile)
toile_module_test(fuzz_regression_tests LIBRARIES toile_fuzz_entries SOURCES fuzz/regression_test.cpp)
if(TOILE_BUILD_STUDIO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/studio/tests.cmake)
endif()
