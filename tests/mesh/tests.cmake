toile_module_test(mesh_tests LIBRARIES toile_mesh SOURCES mesh/triangle_mesh_test.cpp)
