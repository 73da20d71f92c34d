#pragma once
// The OpenGL 3.3 core drawing of a scene (meshes, camera, studio lights),
// independent of how the context was made: the CLI's previews draw it into
// an offscreen EGL context (offscreen.hpp), the studio into a
// QOpenGLWidget's. The caller makes the context current and binds the
// framebuffer to draw into; the renderer draws into whatever is bound.
//
// Shading is a soft studio look in linear RGB: a sky/ground hemisphere
// ambient plus a three-point rig of key, fill and rim lights fixed to the
// camera (so every view is lit alike), Blinn-Phong highlights (Blinn 1977,
// "Models of light reflection for computer synthesized pictures"), and a
// darkening toward the floor below the scene's lowest point (contact
// shading). The shader writes sRGB-encoded colour (IEC 61966-2-1), so the
// target is a plain 8-bit RGBA buffer.
//
// GL entry points come from libOpenGL (glvnd) with GL_GLEXT_PROTOTYPES:
// glvnd dispatches them to whichever vendor owns the current context, EGL's
// or Qt's, so no loader is needed.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "toile/render/camera.hpp"

namespace toile::render {

/// An 8-bit sRGB-encoded RGBA image, rows top-down.
struct RenderImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width · height · 4 bytes
};

/// One mesh of a scene, in plain arrays.
struct SceneMesh {
  std::vector<float> positions;        ///< m, x y z per vertex
  std::vector<float> normals;          ///< unit normal x y z per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
  std::vector<float> uvs;              ///< empty, or u v per vertex (the texture repeats)
  /// Empty, or linear RGB per vertex multiplying base_color (a fit map).
  std::vector<float> colors;
  /// Empty, or sRGB-encoded RGBA8 multiplying base_color (alpha ignored); its
  /// row 0 lies at v = 0 (glTF's convention: flip v for OBJ's).
  RenderImage texture;
  Eigen::Vector3f base_color = Eigen::Vector3f(0.6f, 0.6f, 0.6f);  ///< linear RGB albedo, 0..1
  float shininess = 24.0f;  ///< Blinn-Phong exponent: ~8 for matte cloth, 64+ for skin
  float specular = 0.12f;   ///< highlight strength, 0..1
  /// Cloth: back faces are drawn too, lit with the flipped normal and
  /// slightly darker so inside and outside read apart. Otherwise back faces
  /// are culled.
  bool two_sided = false;
};

/// What to draw.
struct Scene {
  std::vector<SceneMesh> meshes;
  Eigen::Vector3f background = Eigen::Vector3f(0.42f, 0.44f, 0.47f);  ///< linear RGB
  /// Darken surfaces near the scene's lowest point (the floor), as ambient
  /// light is blocked where a body meets the ground.
  bool contact_shading = true;
};

/// Throws InputError naming the mesh and the place unless each mesh has
/// positions (a multiple of 3, finite), one normal per vertex, indices in
/// range in threes, uvs empty or one pair per vertex, colours empty or one
/// finite RGB per vertex, and a texture that is
/// either empty or width · height · 4 bytes with uvs to map it.
void validate_scene(const Scene& scene);

/// The sRGB encoding of a linear value in [0, 1] (IEC 61966-2-1), as the
/// shader writes it: the 8-bit value a linear colour turns into.
std::uint8_t encode_srgb8(float linear);

/// Draws scenes with the OpenGL context current at construction. Every call
/// must have that same context current; the destructor too (it frees the GL
/// objects it made). Not copyable.
class SceneRenderer {
 public:
  /// Compiles the shaders. Throws OutputError with the GL log when they do
  /// not compile or link, or when the context is not OpenGL 3.3 or later.
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Uploads the scene's meshes and textures, replacing the previous scene.
  /// Validates it first (validate_scene).
  void set_scene(const Scene& scene);

  /// Replaces the positions and normals of mesh `mesh` of the scene (same
  /// vertex count; topology, uvs and colours kept), as a simulation moves a
  /// garment between frames without uploading the scene again. Throws
  /// InputError for another mesh or vertex count or a non-finite vertex,
  /// OutputError when GL fails.
  void update_vertices(std::size_t mesh, const std::vector<float>& positions,
                       const std::vector<float>& normals);

  /// Clears the bound framebuffer's (0, 0, width, height) viewport to the
  /// background and draws the scene from `camera` into it, with depth test.
  /// The framebuffer needs a depth buffer; it may be multisampled. Throws
  /// InputError for a non-positive size, OutputError when GL reports an error.
  /// Leaves depth test on, blending off, culling as the last mesh wanted, and
  /// no program, vertex array or texture bound; sizes are in device pixels.
  void draw(const Camera& camera, int width, int height);

 private:
  struct Gpu;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace toile::render
