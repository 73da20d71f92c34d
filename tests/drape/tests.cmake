toile_module_test(drape_tests LIBRARIES toile_drape
                  SOURCES drape/drape_test.cpp drape/drape_quality_test.cpp drape/body_import_test.cpp
                          drape/layers_test.cpp)
# Placements carried between the shared bodies: each test loads bodies and
# patterns (4-15 s apiece under ASan), so slow like the drape matrix.
toile_module_test(drape_placement_tests LIBRARIES toile_drape
                  SOURCES drape/carried_placement_test.cpp LABELS slow)
toile_module_test(drape_matrix_tests LIBRARIES toile_drape SOURCES drape/drape_matrix_test.cpp
                  LABELS slow)
# Self-collision: a sheet folding onto the floor and whole drapes, each
# seconds long, so slow.
toile_module_test(drape_self_collision_tests LIBRARIES toile_drape
                  SOURCES drape/self_collision_test.cpp LABELS slow)
