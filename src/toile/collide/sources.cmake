# collide/: the Collider interface, the floor, and the body collider (octree,
# Provot's continuous point–triangle test, response).
toile_module(collide
  SOURCES collide/collider.cpp collide/point_triangle.cpp collide/octree.cpp
          collide/body_collider.cpp collide/self_collider.cpp
  DEPENDS toile_mesh Eigen3::Eigen TBB::tbb)
