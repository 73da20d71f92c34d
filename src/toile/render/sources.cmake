# render/: the offscreen OpenGL renderer (EGL, OpenGL 3.3 core) shared by the
# CLI's draping previews and the studio. Stands alone: plain arrays in, RGBA
# images out.
add_library(toile_render
  render/camera.cpp
  render/scene_renderer.cpp
  render/offscreen.cpp
)
target_include_directories(toile_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_render
  PUBLIC toile_base Eigen3::Eigen
  PRIVATE OpenGL::OpenGL OpenGL::EGL toile_warnings)
