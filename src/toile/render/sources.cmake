# render/: the offscreen OpenGL renderer (EGL, OpenGL 3.3 core) shared by the
# CLI's draping previews and the studio. Stands alone: plain arrays in, RGBA
# images out.
toile_module(render
  SOURCES render/camera.cpp render/scene_renderer.cpp render/offscreen.cpp
  DEPENDS toile_base Eigen3::Eigen
  PRIVATE_DEPENDS OpenGL::OpenGL OpenGL::EGL)
