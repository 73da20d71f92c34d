toile_module_test(mesh_tests LIBRARIES toile_mesh assimp::assimp
  SOURCES mesh/triangle_mesh_test.cpp mesh/mesh_check_test.cpp mesh/mesh_io_test.cpp
          mesh/self_intersection_test.cpp)
