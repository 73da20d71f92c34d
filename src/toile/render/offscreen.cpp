#include "toile/render/offscreen.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <sstream>
#include <vector>

#include "toile/error.hpp"
#include "toile/render/gl.hpp"

namespace toile::render {
namespace {

std::string egl_error() {
  std::ostringstream out;
  out << "EGL error 0x" << std::hex << eglGetError();
  return out.str();
}

bool has_extension(const char* extensions, const char* name) {
  if (extensions == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = std::strstr(extensions, name); p != nullptr;
       p = std::strstr(p + length, name)) {
    const bool starts = p == extensions || p[-1] == ' ';
    const bool ends = p[length] == '\0' || p[length] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// A display that initializes, or EGL_NO_DISPLAY with why added to `failures`.
//
// Displays are never terminated: EGL keeps one per platform for the whole
// process, eglTerminate would end it for every other context on it, and
// Mesa's driver, unloaded then, leaves its caches (allocated once per
// process) unreferenced, which LeakSanitizer reports without a symbol to
// suppress. Contexts are destroyed; the display lives until the process exits.
EGLDisplay initialize(EGLDisplay display, const char* what, std::string& failures) {
  if (display == EGL_NO_DISPLAY) {
    failures += std::string(failures.empty() ? "" : "; ") + what + ": no display";
    return EGL_NO_DISPLAY;
  }
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    failures += std::string(failures.empty() ? "" : "; ") + what + ": " + egl_error();
    return EGL_NO_DISPLAY;
  }
  return display;
}

EGLDisplay open_display(std::string& failures) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr ||
      !has_extension(client_extensions, "EGL_EXT_platform_base")) {
    failures = "no EGL platforms, is libegl-mesa0 installed?";
  } else {
    if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
      const EGLDisplay display = initialize(
          get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
          "surfaceless platform", failures);
      if (display != EGL_NO_DISPLAY) return display;
    } else {
      failures = "surfaceless platform: not offered";
    }
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (query_devices != nullptr && has_extension(client_extensions, "EGL_EXT_platform_device")) {
      EGLDeviceEXT device = nullptr;
      EGLint count = 0;
      if (query_devices(1, &device, &count) == EGL_TRUE && count > 0) {
        const EGLDisplay display = initialize(
            get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr), "EGL device", failures);
        if (display != EGL_NO_DISPLAY) return display;
      } else {
        failures += "; EGL device: none";
      }
    }
  }
  return initialize(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default display", failures);
}

}  // namespace

struct OffscreenContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string description;
};

OffscreenContext::OffscreenContext() : egl_(std::make_unique<Egl>()) {
  std::string failures;
  egl_->display = open_display(failures);
  if (egl_->display == EGL_NO_DISPLAY) {
    throw OutputError("no OpenGL: EGL could not open a display (" + failures + ")");
  }
  const auto fail = [&](const std::string& why) {
    if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
    return OutputError("no OpenGL: " + why);
  };
  const char* extensions = eglQueryString(egl_->display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    throw fail(
        "the EGL display cannot make a context current without a surface "
        "(no EGL_KHR_surfaceless_context)");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    throw fail("EGL offers no desktop OpenGL (" + egl_error() + ")");
  }
  // Any OpenGL config will do: drawing goes to framebuffer objects.
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (eglChooseConfig(egl_->display, config_attributes, &config, 1, &config_count) != EGL_TRUE ||
      config_count == 0) {
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
      throw fail("EGL has no OpenGL config (" + egl_error() + ")");
    }
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  egl_->context = eglCreateContext(egl_->display, config, EGL_NO_CONTEXT, context_attributes);
  if (egl_->context == EGL_NO_CONTEXT) {
    throw fail("EGL could not create an OpenGL 3.3 core context (" + egl_error() + ")");
  }
  if (eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE) {
    throw fail("EGL could not make the OpenGL context current (" + egl_error() + ")");
  }
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (renderer == nullptr || version == nullptr) {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    throw fail("the OpenGL context answers no GL_RENDERER (is libOpenGL from glvnd?)");
  }
  egl_->description = std::string(renderer) + ", " + version;
}

OffscreenContext::~OffscreenContext() {
  eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl_->display, egl_->context);
}

void OffscreenContext::make_current() {
  // The bound API is per thread, and eglGetCurrentContext answers for it.
  eglBindAPI(EGL_OPENGL_API);
  if (eglGetCurrentContext() == egl_->context) return;
  if (eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context) != EGL_TRUE) {
    throw OutputError("OpenGL: EGL could not make the offscreen context current (" + egl_error() +
                      ")");
  }
}

const std::string& OffscreenContext::description() const {
  return egl_->description;
}

// The multisampled framebuffer drawn into and the single-sampled one it
// resolves to, for one image size.
struct OffscreenRenderer::Targets {
  int samples = 1;
  int width = 0;
  int height = 0;
  GLuint multisampled = 0;
  std::array<GLuint, 2> multisampled_buffers{};  // colour, depth
  GLuint resolved = 0;
  GLuint resolved_color = 0;

  void free() {
    if (multisampled != 0) {
      glDeleteFramebuffers(1, &multisampled);
      glDeleteRenderbuffers(2, multisampled_buffers.data());
      glDeleteFramebuffers(1, &resolved);
      glDeleteRenderbuffers(1, &resolved_color);
    }
    multisampled = resolved = resolved_color = 0;
    multisampled_buffers = {};
    width = height = 0;
  }

  void resize(int new_width, int new_height) {
    if (new_width == width && new_height == height) return;
    free();
    glGenFramebuffers(1, &multisampled);
    glGenRenderbuffers(2, multisampled_buffers.data());
    glBindRenderbuffer(GL_RENDERBUFFER, multisampled_buffers[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, new_width, new_height);
    glBindRenderbuffer(GL_RENDERBUFFER, multisampled_buffers[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, new_width,
                                     new_height);
    glBindFramebuffer(GL_FRAMEBUFFER, multisampled);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              multisampled_buffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              multisampled_buffers[1]);
    const GLenum multisampled_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    glGenFramebuffers(1, &resolved);
    glGenRenderbuffers(1, &resolved_color);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, new_width, new_height);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolved_color);
    const GLenum resolved_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (multisampled_status != GL_FRAMEBUFFER_COMPLETE ||
        resolved_status != GL_FRAMEBUFFER_COMPLETE) {
      free();
      check_gl("making the framebuffers");
      throw OutputError("OpenGL: the " + std::to_string(new_width) + " × " +
                        std::to_string(new_height) + " px framebuffers are incomplete");
    }
    check_gl("making the framebuffers");
    width = new_width;
    height = new_height;
  }
};

OffscreenRenderer::OffscreenRenderer(int samples)
    : context_(std::make_unique<OffscreenContext>()),
      renderer_(std::make_unique<SceneRenderer>()),
      targets_(std::make_unique<Targets>()) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  targets_->samples = std::clamp(samples, 1, std::max(1, max_samples));
}

OffscreenRenderer::~OffscreenRenderer() {
  // The GL objects go while their context is current, before it goes.
  context_->make_current();
  targets_->free();
  renderer_.reset();
}

void OffscreenRenderer::set_scene(const Scene& scene) {
  context_->make_current();
  renderer_->set_scene(scene);
}

void OffscreenRenderer::update_vertices(std::size_t mesh, const std::vector<float>& positions,
                                        const std::vector<float>& normals) {
  context_->make_current();
  renderer_->update_vertices(mesh, positions, normals);
}

RenderImage OffscreenRenderer::render(const Camera& camera, int width, int height) {
  if (width < 1 || height < 1 || width > max_render_size || height > max_render_size) {
    throw InputError("render: image size " + std::to_string(width) + " × " +
                     std::to_string(height) + " px is not within 1.." +
                     std::to_string(max_render_size) + " px");
  }
  context_->make_current();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    throw InputError("render: image size " + std::to_string(width) + " × " +
                     std::to_string(height) + " px exceeds the driver's " +
                     std::to_string(max_size) + " px");
  }
  targets_->resize(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->multisampled);
  renderer_->draw(camera, width, height);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets_->multisampled);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, targets_->resolved);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->resolved);
  RenderImage image;
  image.width = width;
  image.height = height;
  const std::size_t row_bytes = 4 * static_cast<std::size_t>(width);
  std::vector<std::uint8_t> bottom_up(row_bytes * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("reading the rendered image back");

  // GL's rows run bottom-up; images' top-down.
  image.rgba.resize(bottom_up.size());
  for (int y = 0; y < height; ++y) {
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(row_bytes) * (height - 1 - y),
                row_bytes, image.rgba.begin() + static_cast<std::ptrdiff_t>(row_bytes) * y);
  }
  return image;
}

int OffscreenRenderer::samples() const {
  return targets_->samples;
}

const std::string& OffscreenRenderer::description() const {
  return context_->description();
}

RenderImage render_offscreen(const Scene& scene, const Camera& camera, int width, int height) {
  OffscreenRenderer renderer;
  renderer.set_scene(scene);
  return renderer.render(camera, width, height);
}

}  // namespace toile::render
