toile_module_test(collide_tests LIBRARIES toile_collide
  SOURCES collide/plane_collider_test.cpp collide/point_triangle_test.cpp collide/octree_test.cpp
          collide/body_collider_test.cpp collide/self_collider_test.cpp)
