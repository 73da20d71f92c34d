toile_module_test(pattern_tests LIBRARIES toile_pattern
                  SOURCES pattern/discretize_test.cpp pattern/garment_test.cpp
                          pattern/cloth_format_test.cpp pattern/piece_role_test.cpp)
toile_module_test(pattern_io_tests LIBRARIES toile_pattern
                  SOURCES pattern/pattern_json_test.cpp pattern/garmentcode_test.cpp)
