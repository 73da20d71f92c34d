toile_module_test(sim_tests LIBRARIES toile_sim
                  SOURCES sim/cloth_model_test.cpp sim/fabric_test.cpp sim/solver_test.cpp
                          sim/drape_test.cpp sim/sewing_test.cpp sim/garment_cloth_test.cpp)
