toile_module_test(fault_tests LIBRARIES toile_mapping toile_pattern toile_mesh
                  SOURCES faults/save_faults_test.cpp faults/save_targets_test.cpp)
