#pragma once
// Headless rendering: an EGL context with no window (Mesa's surfaceless
// platform, which needs neither a display server nor a GPU: llvmpipe renders
// on the CPU), and the renderer that draws scenes in it into a multisampled
// framebuffer and reads the resolved image back. The CLI's draping previews
// use it; the studio draws with SceneRenderer in its own context instead.

#include <memory>
#include <string>

#include "toile/render/camera.hpp"
#include "toile/render/scene_renderer.hpp"

namespace toile::render {

/// The largest image width or height rendered offscreen (px).
inline constexpr int max_render_size = 8192;

/// An OpenGL 3.3 core context without a surface, current on the thread that
/// made it. The display is tried on EGL's surfaceless platform
/// (EGL_MESA_platform_surfaceless), then on the first EGL device
/// (EGL_EXT_platform_device), then EGL's default display. The display stays
/// initialized until the process exits (EGL shares it among all contexts of
/// the process); the context goes with the object. Use it from one thread at
/// a time. Not copyable.
class OffscreenContext {
 public:
  /// Throws OutputError starting "no OpenGL: " and saying what failed when
  /// no display, 3.3 core context or surfaceless binding can be had.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes the context current on the calling thread.
  void make_current();

  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)
  /// Mesa 22.3.6", for logs.
  const std::string& description() const;

 private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
};

/// An offscreen context with a scene renderer and its framebuffers: make
/// one and render every view with it (a context takes a while to make).
/// Not copyable; use from one thread at a time.
class OffscreenRenderer {
 public:
  /// `samples`: the multisampling of the framebuffer (1 for none; clamped to
  /// what the driver offers). Throws OutputError as OffscreenContext does.
  explicit OffscreenRenderer(int samples = 8);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// The scene every later render draws (SceneRenderer::set_scene).
  void set_scene(const Scene& scene);

  /// Moves a mesh of the scene (SceneRenderer::update_vertices).
  void update_vertices(std::size_t mesh, const std::vector<float>& positions,
                       const std::vector<float>& normals);

  /// The scene from `camera`, `width` × `height` px (each 1..max_render_size).
  /// Throws InputError for another size, OutputError when GL fails.
  RenderImage render(const Camera& camera, int width, int height);

  /// The multisampling in use.
  int samples() const;

  /// The context's description (OffscreenContext::description).
  const std::string& description() const;

 private:
  struct Targets;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<Targets> targets_;
};

/// One image of `scene` from `camera`, in a context made for it: for a
/// single view. Throws as OffscreenRenderer does.
RenderImage render_offscreen(const Scene& scene, const Camera& camera, int width, int height);

}  // namespace toile::render
