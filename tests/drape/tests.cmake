toile_module_test(drape_tests LIBRARIES toile_drape
                  SOURCES drape/drape_test.cpp drape/drape_quality_test.cpp drape/body_import_test.cpp
                          drape/carried_placement_test.cpp)
toile_module_test(drape_matrix_tests LIBRARIES toile_drape SOURCES drape/drape_matrix_test.cpp
                  LABELS slow)
