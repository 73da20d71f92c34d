# collide/: the Collider interface, the floor, and the body collider (octree,
# Provot's continuous point–triangle test, response).
add_library(toile_collide
  collide/collider.cpp
  collide/point_triangle.cpp
  collide/octree.cpp
  collide/body_collider.cpp
)
target_include_directories(toile_collide PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_collide PUBLIC toile_mesh Eigen3::Eigen TBB::tbb PRIVATE toile_warnings)
