# avatar/: the built-in parametric body (an implicit surface around a
# skeleton, polygonized and smoothed) and landmarks found on any body.
toile_module(avatar
  SOURCES avatar/avatar.cpp avatar/body_model.cpp avatar/body_shapes.cpp avatar/body_frame.cpp
          avatar/body_slicer.cpp avatar/convex_hull.cpp avatar/isosurface.cpp
          avatar/landmark_finders.cpp avatar/landmarks.cpp
  DEPENDS toile_mesh toile_geometry toile_base Eigen3::Eigen
  PRIVATE_DEPENDS TBB::tbb nlohmann_json::nlohmann_json)
