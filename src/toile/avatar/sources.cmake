# avatar/: the built-in parametric body (an implicit surface around a
# skeleton, polygonized and smoothed) and landmarks found on any body.
add_library(toile_avatar
  avatar/avatar.cpp
  avatar/body_frame.cpp
  avatar/body_slicer.cpp
  avatar/convex_hull.cpp
  avatar/isosurface.cpp
  avatar/landmark_finders.cpp
  avatar/landmarks.cpp
)
target_include_directories(toile_avatar PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_avatar PUBLIC toile_mesh toile_base Eigen3::Eigen
                      PRIVATE TBB::tbb nlohmann_json::nlohmann_json toile_warnings)
