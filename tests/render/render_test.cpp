#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <set>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/render/offscreen.hpp"

namespace toile::render {
namespace {

using V = Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

void add_vertex(SceneMesh& mesh, const V& p, const V& n) {
  for (int k = 0; k < 3; ++k) {
    mesh.positions.push_back(static_cast<float>(p[k]));
    mesh.normals.push_back(static_cast<float>(n[k]));
  }
}

// A UV sphere: `slices` around y, `stacks` from pole to pole.
SceneMesh sphere(const V& centre, double radius, int slices, int stacks) {
  SceneMesh mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double polar = pi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double azimuth = 2.0 * pi * j / slices;
      const V n(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                std::sin(polar) * std::cos(azimuth));
      add_vertex(mesh, centre + radius * n, n);
    }
  }
  const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      // Counter-clockwise seen from outside.
      if (i > 0)
        mesh.indices.insert(mesh.indices.end(), {index(i, j), index(i + 1, j), index(i, j + 1)});
      if (i + 1 < stacks) {
        mesh.indices.insert(mesh.indices.end(),
                            {index(i, j + 1), index(i + 1, j), index(i + 1, j + 1)});
      }
    }
  }
  return mesh;
}

// A torus around the y axis, tube radius `minor` about a circle of `major`.
SceneMesh torus(double major, double minor, int rings, int sides) {
  SceneMesh mesh;
  for (int i = 0; i <= rings; ++i) {
    const double u = 2.0 * pi * i / rings;
    const V radial(std::sin(u), 0, std::cos(u));
    for (int j = 0; j <= sides; ++j) {
      const double v = 2.0 * pi * j / sides;
      const V n = std::cos(v) * radial + std::sin(v) * V::UnitY();
      add_vertex(mesh, major * radial + minor * n, n);
    }
  }
  const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(i * (sides + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      mesh.indices.insert(mesh.indices.end(), {index(i, j), index(i + 1, j), index(i + 1, j + 1),
                                               index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  return mesh;
}

// An open tube (a skirt) around the y axis, from y0 to y1, normals outward.
SceneMesh tube(double radius, double y0, double y1, int slices) {
  SceneMesh mesh;
  for (int j = 0; j <= slices; ++j) {
    const double a = 2.0 * pi * j / slices;
    const V n(std::sin(a), 0, std::cos(a));
    add_vertex(mesh, radius * n + V(0, y0, 0), n);
    add_vertex(mesh, radius * n + V(0, y1, 0), n);
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
    const std::uint32_t b = 2 * j;
    mesh.indices.insert(mesh.indices.end(), {b, b + 2, b + 3, b, b + 3, b + 1});
  }
  return mesh;
}

// The square [−h, h]² at depth z, facing +z (or −z when `facing_minus_z`).
SceneMesh quad(double h, double z, bool facing_minus_z) {
  SceneMesh mesh;
  const V n(0, 0, facing_minus_z ? -1 : 1);
  add_vertex(mesh, V(-h, -h, z), n);
  add_vertex(mesh, V(h, -h, z), n);
  add_vertex(mesh, V(h, h, z), n);
  add_vertex(mesh, V(-h, h, z), n);
  mesh.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
  mesh.indices = facing_minus_z ? std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2}
                                : std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3};
  return mesh;
}

Camera looking_down_minus_z(double distance) {
  Camera camera;
  camera.eye = V(0, 0, distance);
  camera.target = V::Zero();
  camera.fov_y_degrees = 30.0;
  camera.near_m = 0.5;
  camera.far_m = 20.0;
  return camera;
}

struct Rgb {
  int r, g, b;
  bool operator==(const Rgb&) const = default;
};

Rgb pixel(const RenderImage& image, int x, int y) {
  const std::size_t i = 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                             static_cast<std::size_t>(x));
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

Rgb background_pixel(const Scene& scene) {
  return {encode_srgb8(scene.background.x()), encode_srgb8(scene.background.y()),
          encode_srgb8(scene.background.z())};
}

double decode_srgb(int value) {
  const double c = value / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// One renderer for every test: a context takes a while to make.
class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      renderer_ = std::make_unique<OffscreenRenderer>(4);
    } catch (const OutputError& error) {
      skip_reason_ = error.what();
    }
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  void SetUp() override {
    if (!renderer_) GTEST_SKIP() << "no offscreen OpenGL here: " << skip_reason_;
  }
  RenderImage render(const Scene& scene, const Camera& camera, int width, int height) {
    renderer_->set_scene(scene);
    return renderer_->render(camera, width, height);
  }

  static std::unique_ptr<OffscreenRenderer> renderer_;
  static std::string skip_reason_;
};
std::unique_ptr<OffscreenRenderer> Render::renderer_;
std::string Render::skip_reason_;

TEST(EncodeSrgb8, FollowsTheStandardCurve) {
  EXPECT_EQ(encode_srgb8(0.0f), 0);
  EXPECT_EQ(encode_srgb8(1.0f), 255);
  EXPECT_EQ(encode_srgb8(2.0f), 255);
  EXPECT_EQ(encode_srgb8(0.001f), 3);   // linear segment: 12.92 · 0.001 · 255
  EXPECT_EQ(encode_srgb8(0.5f), 188);   // 1.055 · 0.5^(1/2.4) − 0.055
  EXPECT_EQ(encode_srgb8(0.22f), 129);  // 255 · (1.055 · 0.22^(1/2.4) − 0.055) = 129.1
}

TEST(ValidateScene, NamesTheMeshAndTheFault) {
  Scene scene;
  scene.meshes.push_back(quad(1, 0, false));
  EXPECT_NO_THROW(validate_scene(scene));
  scene.meshes.push_back(quad(1, 0, false));
  scene.meshes[1].indices[4] = 4;
  try {
    validate_scene(scene);
    FAIL() << "index out of range accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("scene mesh 1: triangle 1"), std::string::npos)
        << error.what();
  }
  scene.meshes[1] = quad(1, 0, false);
  scene.meshes[1].normals.pop_back();
  EXPECT_THROW(validate_scene(scene), InputError);
  scene.meshes[1] = quad(1, 0, false);
  scene.meshes[1].texture = {2, 2, std::vector<std::uint8_t>(15)};
  EXPECT_THROW(validate_scene(scene), InputError);
  scene.meshes[1].uvs.clear();
  scene.meshes[1].texture.rgba.resize(16);
  EXPECT_THROW(validate_scene(scene), InputError);  // a texture without uvs
}

// A unit sphere 5 m away: its silhouette is the circle of angular radius
// asin(1/5), tan(asin(1/5)) / tan(15°) of the half-height in the image.
TEST_F(Render, SphereCoversItsAnalyticDisc) {
  Scene scene;
  scene.meshes.push_back(sphere(V::Zero(), 1.0, 192, 96));
  const int size = 200;
  const RenderImage image = render(scene, looking_down_minus_z(5.0), size, size);
  ASSERT_EQ(image.width, size);
  ASSERT_EQ(image.height, size);
  ASSERT_EQ(image.rgba.size(), 4u * size * size);

  const double radius_px =
      std::tan(std::asin(1.0 / 5.0)) / std::tan(15.0 * pi / 180.0) * size / 2.0;
  const Rgb background = background_pixel(scene);
  int covered = 0;
  int min_x = size, max_x = -1, min_y = size, max_y = -1;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double r = std::hypot(x + 0.5 - size / 2.0, y + 0.5 - size / 2.0);
      const bool is_background = pixel(image, x, y) == background;
      if (r < radius_px - 1.0) {
        ASSERT_FALSE(is_background) << x << ", " << y;
      }
      if (r > radius_px + 1.0) {
        ASSERT_TRUE(is_background) << x << ", " << y;
      }
      if (!is_background) {
        ++covered;
        min_x = std::min(min_x, x), max_x = std::max(max_x, x);
        min_y = std::min(min_y, y), max_y = std::max(max_y, y);
      }
    }
  }
  EXPECT_NEAR(covered / (pi * radius_px * radius_px), 1.0, 0.03);
  EXPECT_NEAR((min_x + max_x + 1) / 2.0, size / 2.0, 1.0);
  EXPECT_NEAR((min_y + max_y + 1) / 2.0, size / 2.0, 1.0);
  EXPECT_NEAR((max_x - min_x + 1) / 2.0, radius_px, 1.0);
  EXPECT_NEAR((max_y - min_y + 1) / 2.0, radius_px, 1.0);
}

// Shaded, not flat: many tones; the key light from the upper left makes the
// upper-left of the sphere brighter than its lower-right.
TEST_F(Render, SphereIsShadedWithTheKeyFromTheUpperLeft) {
  Scene scene;
  scene.meshes.push_back(sphere(V::Zero(), 1.0, 96, 48));
  const RenderImage image = render(scene, looking_down_minus_z(5.0), 160, 160);
  std::set<int> tones;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 160; ++x) tones.insert(pixel(image, x, y).g);
  }
  EXPECT_GT(tones.size(), 60u);
  const Rgb upper_left = pixel(image, 80 - 25, 80 - 25);
  const Rgb lower_right = pixel(image, 80 + 25, 80 + 25);
  EXPECT_GT(upper_left.g, lower_right.g + 40);
  // Nothing blown out: the brightest point of a grey (0.6) sphere stays below white.
  EXPECT_LT(*tones.rbegin(), 250);
}

// Two single-sided quads back to back: red facing +z, blue facing −z. The
// front view (from +z) sees the red one, the back view the blue one.
TEST_F(Render, FrontAndBackViewsSeeTheirSides) {
  Scene scene;
  scene.meshes.push_back(quad(0.5, 0.01, false));
  scene.meshes.back().base_color = Eigen::Vector3f(0.8f, 0.05f, 0.05f);
  scene.meshes.push_back(quad(0.5, -0.01, true));
  scene.meshes.back().base_color = Eigen::Vector3f(0.05f, 0.05f, 0.8f);
  const Eigen::AlignedBox3d box(V(-0.5, -0.5, -0.01), V(0.5, 0.5, 0.01));
  const Rgb front = pixel(render(scene, view_camera(box, View::front, 1.0), 64, 64), 32, 32);
  const Rgb back = pixel(render(scene, view_camera(box, View::back, 1.0), 64, 64), 32, 32);
  EXPECT_GT(front.r, 3 * front.b);
  EXPECT_GT(back.b, 3 * back.r);
}

// A quad facing +z seen from behind: culled when single-sided; lit with the
// flipped normal and dimmed when two-sided.
TEST_F(Render, TwoSidedLightsTheBackFace) {
  Scene scene;
  scene.meshes.push_back(quad(0.5, 0.0, false));
  scene.contact_shading = false;
  const Eigen::AlignedBox3d box(V(-0.5, -0.5, 0), V(0.5, 0.5, 0));
  const Camera from_front = view_camera(box, View::front, 1.0);
  const Camera from_back = view_camera(box, View::back, 1.0);
  EXPECT_EQ(pixel(render(scene, from_back, 64, 64), 32, 32), background_pixel(scene));

  scene.meshes[0].two_sided = true;
  const Rgb front = pixel(render(scene, from_front, 64, 64), 32, 32);
  const Rgb back = pixel(render(scene, from_back, 64, 64), 32, 32);
  EXPECT_NE(back, background_pixel(scene));
  // The lights follow the camera and the hemisphere sees a vertical quad
  // alike from both sides: only the back-face dimming differs.
  const double ratio = decode_srgb(back.g) / decode_srgb(front.g);
  EXPECT_NEAR(ratio, 0.78, 0.03);
}

// A texture red on its left half, green on its right, on a quad filling
// the middle of the image: each half where it belongs.
TEST_F(Render, TextureMapsByUv) {
  Scene scene;
  scene.meshes.push_back(quad(0.5, 0.0, false));
  scene.meshes[0].base_color = Eigen::Vector3f(1, 1, 1);
  RenderImage& texture = scene.meshes[0].texture;
  texture = {8, 1, {}};
  for (int x = 0; x < 8; ++x) {
    texture.rgba.insert(texture.rgba.end(),
                        {std::uint8_t(x < 4 ? 220 : 10), std::uint8_t(x < 4 ? 10 : 220), 10, 255});
  }
  const RenderImage image = render(scene, looking_down_minus_z(3.0), 96, 96);
  // The quad spans ±0.5 / (3 tan 15°) = ±0.622 of the half-width about the centre.
  const Rgb left = pixel(image, 48 - 15, 48);
  const Rgb right = pixel(image, 48 + 15, 48);
  EXPECT_GT(left.r, 3 * left.g);
  EXPECT_GT(right.g, 3 * right.r);
}

// Vertex colours multiply the base colour: a quad red on the left, green
// on the right (a fit map colours a garment this way).
TEST_F(Render, VertexColoursMultiplyTheBaseColour) {
  Scene scene;
  scene.meshes.push_back(quad(0.5, 0.0, false));
  scene.meshes[0].base_color = Eigen::Vector3f(1, 1, 1);
  scene.meshes[0].uvs.clear();
  scene.meshes[0].colors = {0.9f,  0.02f, 0.02f, 0.02f, 0.9f,  0.02f,
                            0.02f, 0.9f,  0.02f, 0.9f,  0.02f, 0.02f};
  const RenderImage image = render(scene, looking_down_minus_z(3.0), 96, 96);
  // 25 px from the centre of a quad ±30 px wide: 92% of the side's colour,
  // compared in linear light (red 0.83 against green 0.09 at the left).
  const Rgb left = pixel(image, 48 - 25, 48);
  const Rgb right = pixel(image, 48 + 25, 48);
  EXPECT_GT(decode_srgb(left.r), 5 * decode_srgb(left.g));
  EXPECT_GT(decode_srgb(right.g), 5 * decode_srgb(right.r));
  scene.meshes[0].colors.pop_back();
  EXPECT_THROW(validate_scene(scene), InputError);
}

// Moving a mesh's vertices draws it where they went, as re-uploading the
// moved scene does, bit for bit; a wrong count is refused.
TEST_F(Render, UpdatedVerticesDrawLikeANewScene) {
  Scene scene;
  scene.meshes.push_back(quad(0.3, 0.0, false));
  const Camera camera = looking_down_minus_z(3.0);
  renderer_->set_scene(scene);
  Scene moved = scene;
  for (std::size_t i = 0; i < moved.meshes[0].positions.size(); i += 3) {
    moved.meshes[0].positions[i] += 0.4f;
  }
  renderer_->update_vertices(0, moved.meshes[0].positions, moved.meshes[0].normals);
  const RenderImage updated = renderer_->render(camera, 96, 96);
  EXPECT_EQ(updated.rgba, render(moved, camera, 96, 96).rgba);
  EXPECT_NE(updated.rgba, render(scene, camera, 96, 96).rgba);
  std::vector<float> short_positions = moved.meshes[0].positions;
  short_positions.resize(6);
  EXPECT_THROW(renderer_->update_vertices(0, short_positions, moved.meshes[0].normals), InputError);
  EXPECT_THROW(renderer_->update_vertices(1, moved.meshes[0].positions, moved.meshes[0].normals),
               InputError);
}

TEST_F(Render, SameSceneTwiceGivesIdenticalPixels) {
  Scene scene;
  scene.meshes.push_back(torus(0.6, 0.25, 64, 32));
  scene.meshes.push_back(tube(0.9, -0.3, 0.3, 48));
  scene.meshes.back().two_sided = true;
  const Eigen::AlignedBox3d box(V(-0.9, -0.3, -0.9), V(0.9, 0.3, 0.9));
  const Camera camera = view_camera(box, View::three_quarter, 4.0 / 3.0);
  const RenderImage first = render(scene, camera, 160, 120);
  const RenderImage second = render(scene, camera, 160, 120);
  EXPECT_EQ(first.rgba, second.rgba);
  const RenderImage smaller = renderer_->render(camera, 80, 60);  // resized targets
  EXPECT_EQ(smaller.rgba.size(), 4u * 80 * 60);
  EXPECT_EQ(renderer_->render(camera, 160, 120).rgba, first.rgba);
}

// A second context, made and destroyed while the first lives, draws the
// same pixels and leaves the first one working.
TEST_F(Render, ContextsAreIndependent) {
  Scene scene;
  scene.meshes.push_back(torus(0.6, 0.25, 48, 24));
  const Camera camera = looking_down_minus_z(4.0);
  const RenderImage first = render(scene, camera, 48, 48);
  {
    OffscreenRenderer other(renderer_->samples());
    other.set_scene(scene);
    EXPECT_EQ(other.render(camera, 48, 48).rgba, first.rgba);
  }
  EXPECT_EQ(renderer_->render(camera, 48, 48).rgba, first.rgba);
  const RenderImage single = render_offscreen(scene, camera, 48, 32);
  ASSERT_EQ(single.rgba.size(), 4u * 48 * 32);
  // The ring seen edge-on: a band ±0.25 m / (4 m · tan 15°) = ±0.23 of the half-height.
  EXPECT_NE(pixel(single, 24, 16), background_pixel(scene));
  EXPECT_EQ(pixel(single, 24, 2), background_pixel(scene));
}

TEST_F(Render, RefusesZeroAndHugeSizes) {
  const Camera camera = looking_down_minus_z(3.0);
  renderer_->set_scene(Scene{});
  EXPECT_THROW(renderer_->render(camera, 0, 64), InputError);
  EXPECT_THROW(renderer_->render(camera, 64, -1), InputError);
  EXPECT_THROW(renderer_->render(camera, max_render_size + 1, 16), InputError);
  EXPECT_THROW(renderer_->render(camera, 16, 100000), InputError);
  // An empty scene is the background.
  const RenderImage image = renderer_->render(camera, 4, 4);
  EXPECT_EQ(pixel(image, 3, 3), background_pixel(Scene{}));
}

// Rows come out top-down: a quad in the upper half of the view lands in the
// image's upper rows. Saved as PNG and read back, the picture is the same;
// TOILE_RENDER_PREVIEWS=DIR keeps a shaded preview there to look at.
TEST_F(Render, RowsAreTopDownAndSurviveAPngRoundTrip) {
  Scene scene;
  scene.meshes.push_back(quad(0.3, 0.0, false));
  for (std::size_t i = 1; i < scene.meshes[0].positions.size(); i += 3) {
    scene.meshes[0].positions[i] += 0.5f;
  }
  const RenderImage image = render(scene, looking_down_minus_z(3.0), 64, 64);
  EXPECT_NE(pixel(image, 32, 10), background_pixel(scene));
  EXPECT_EQ(pixel(image, 32, 54), background_pixel(scene));

  Scene preview;
  preview.meshes.push_back(sphere(V(0, 0.75, 0), 0.45, 128, 64));
  preview.meshes.back().base_color = Eigen::Vector3f(0.62f, 0.45f, 0.36f);
  preview.meshes.back().shininess = 40.0f;
  preview.meshes.push_back(torus(0.5, 0.16, 96, 32));
  preview.meshes.back().base_color = Eigen::Vector3f(0.55f, 0.55f, 0.55f);
  preview.meshes.push_back(tube(0.75, -0.16, 0.2, 96));
  preview.meshes.back().base_color = Eigen::Vector3f(0.10f, 0.22f, 0.45f);
  preview.meshes.back().two_sided = true;
  preview.meshes.back().specular = 0.05f;
  preview.meshes.back().shininess = 8.0f;
  const Eigen::AlignedBox3d box(V(-0.75, -0.16, -0.75), V(0.75, 1.2, 0.75));
  const RenderImage shaded = render(preview, view_camera(box, View::three_quarter, 1.0), 384, 384);

  test::TempDir dir;
  const char* keep = std::getenv("TOILE_RENDER_PREVIEWS");
  const std::filesystem::path path =
      (keep != nullptr ? std::filesystem::path(keep) : dir.path()) / "render_preview.png";
  cv::Mat rgba(shaded.height, shaded.width, CV_8UC4, const_cast<std::uint8_t*>(shaded.rgba.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  ASSERT_TRUE(cv::imwrite(path.string(), bgra));
  cv::Mat read = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(read.type(), CV_8UC4);
  cv::cvtColor(read, read, cv::COLOR_BGRA2RGBA);
  ASSERT_TRUE(read.isContinuous());
  EXPECT_TRUE(std::equal(shaded.rgba.begin(), shaded.rgba.end(), read.data));
}

}  // namespace
}  // namespace toile::render
