toile_test(pattern_tests pattern/discretize_test.cpp pattern/garment_test.cpp pattern/cloth_format_test.cpp
           pattern/piece_role_test.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/pattern/io_tests.cmake)
