#include <gtest/gtest.h>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mesh/mesh_test_util.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile {
namespace {

using test::TempDir;
using testing::box;
using testing::grid;
using testing::has_warning;
using testing::write_text;
using V = Eigen::Vector3d;

std::string joined(const std::vector<std::string>& warnings) {
  std::string s;
  for (const auto& w : warnings) s += w + "; ";
  return s;
}

/// `mesh` as OBJ text written here (not by write_obj), 1-based faces.
std::string obj_text(const TriangleMesh& mesh) {
  std::ostringstream s;
  s.precision(17);
  for (const V& p : mesh.positions) s << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : mesh.triangles) {
    s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  return s.str();
}

std::string ply_text(const TriangleMesh& mesh) {
  std::ostringstream s;
  s.precision(17);
  s << "ply\nformat ascii 1.0\nelement vertex " << mesh.vertex_count()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
    << mesh.triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const V& p : mesh.positions) s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : mesh.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

/// ASCII STL: every facet with its own three corners, as the format stores them.
std::string stl_text(const TriangleMesh& mesh) {
  std::ostringstream s;
  s.precision(17);
  s << "solid box\n";
  for (const auto& t : mesh.triangles) {
    s << "facet normal 0 0 0\nouter loop\n";
    for (int v : t) {
      const V& p = mesh.positions[v];
      s << "vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    s << "endloop\nendfacet\n";
  }
  s << "endsolid box\n";
  return s.str();
}

/// The box of a standing body (0.4 × 1.7 × 0.25 m, y up).
const V kBodyBox(0.4, 1.7, 0.25);

// ---------------------------------------------------------------- real bodies

TEST(ImportMesh, MakeHumanBodyIsInDecimetres) {
  const std::filesystem::path file = TOILE_SHARED_DATA "/bodies/makehuman_body.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  const ImportedMesh body = import_mesh(file);
  EXPECT_DOUBLE_EQ(body.metres_per_unit, 0.1);
  EXPECT_TRUE(body.rotation.isIdentity());
  EXPECT_TRUE(has_warning(body.warnings, "units guessed: decimetres from a height of 16.7"))
      << joined(body.warnings);
  const Eigen::AlignedBox3d bounds = mesh_bounds(body.mesh);
  // y −8.1676 … 8.4913 dm in the file.
  EXPECT_NEAR(bounds.sizes().y(), 1.66589, 1e-5);
  EXPECT_NEAR(bounds.min().y(), -0.81676, 1e-5);
  EXPECT_EQ(body.mesh.vertex_count(), 13380);
  EXPECT_EQ(body.mesh.triangle_count(), 26756);
  EXPECT_TRUE(body.check.closed()) << joined(body.warnings);
  EXPECT_EQ(body.check.inconsistent_edges, 0);
  EXPECT_EQ(body.check.components, 1);
  // Reference: the divergence sum over the file's faces (quads fanned)
  // computed apart in Python, 0.054895 m³; its quads are not all planar, so
  // the triangulation may move it slightly.
  EXPECT_NEAR(body.check.signed_volume_m3, 0.054895, 2e-5);
  EXPECT_EQ(body.warnings.size(), 1u) << joined(body.warnings);
  EXPECT_EQ(body.mesh.normals.size(), body.mesh.positions.size());
  EXPECT_TRUE(body.mesh.uvs.empty());
}

TEST(ImportMesh, GarmentCodeBodyIsInMetres) {
  const std::filesystem::path file = TOILE_SHARED_DATA "/bodies/garmentcode_mean_female.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  const ImportedMesh body = import_mesh(file);
  EXPECT_DOUBLE_EQ(body.metres_per_unit, 1.0);
  EXPECT_TRUE(body.rotation.isIdentity());
  const Eigen::AlignedBox3d bounds = mesh_bounds(body.mesh);
  EXPECT_NEAR(bounds.sizes().y(), 1.662, 1e-3);
  EXPECT_NEAR(bounds.min().y(), 0.0, 1e-6);  // feet on the floor
  EXPECT_EQ(body.mesh.vertex_count(), 23752);
  EXPECT_EQ(body.mesh.triangle_count(), 47500);
  EXPECT_TRUE(body.check.closed()) << joined(body.warnings);
  EXPECT_EQ(body.check.inconsistent_edges, 0);
  EXPECT_EQ(body.check.components, 1);
  // Reference: the divergence sum over the file's triangles computed apart
  // in Python (0.0678524 m³), about a 68 kg body at 1 kg/l.
  EXPECT_NEAR(body.check.signed_volume_m3, 0.0678524, 1e-6);
  EXPECT_TRUE(body.warnings.empty()) << joined(body.warnings);
}

// ---------------------------------------------------------------- formats

class ImportFormats : public ::testing::TestWithParam<std::string> {};

// The same box from each format: hand-written OBJ, PLY and STL text, our
// GLB, and Assimp's own exporters for the rest.
TEST_P(ImportFormats, GiveTheSameBox) {
  const std::string format = GetParam();
  TempDir dir;
  const TriangleMesh mesh = box(kBodyBox);
  const std::filesystem::path obj = dir / "box.obj";
  write_text(obj, obj_text(mesh));
  std::filesystem::path file;
  if (format == "obj") {
    file = obj;
  } else if (format == "ply") {
    file = dir / "box.ply";
    write_text(file, ply_text(mesh));
  } else if (format == "stl") {
    file = dir / "box.stl";
    write_text(file, stl_text(mesh));
  } else if (format == "glb") {
    file = dir / "box.glb";
    const NamedMesh named{"box", mesh};
    write_glb(file, std::span(&named, 1));
  } else {
    // Assimp's exporter ids and their extensions.
    const std::string extension = format == "collada" ? "dae"
                                  : format == "stlb"  ? "stl"
                                  : format == "plyb"  ? "ply"
                                                      : format;
    file = dir / ("box." + extension);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(obj.string(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, format, file.string()), AI_SUCCESS)
        << exporter.GetErrorString();
  }
  const ImportedMesh imported = import_mesh(file);
  EXPECT_EQ(imported.mesh.vertex_count(), 8);
  EXPECT_EQ(imported.mesh.triangle_count(), 12);
  EXPECT_DOUBLE_EQ(imported.metres_per_unit, 1.0);
  EXPECT_TRUE(imported.rotation.isIdentity());
  EXPECT_TRUE(imported.check.closed());
  EXPECT_EQ(imported.check.inconsistent_edges, 0);
  EXPECT_NEAR(imported.check.signed_volume_m3, kBodyBox.prod(), 1e-6);
  EXPECT_TRUE(imported.warnings.empty()) << joined(imported.warnings);
  EXPECT_NEAR((mesh_bounds(imported.mesh).sizes() - kBodyBox).norm(), 0.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Formats, ImportFormats,
                         ::testing::Values("obj", "ply", "stl", "glb", "collada", "stlb", "plyb"));

// ---------------------------------------------------------------- units and axes

void expect_proper_rotation(const Eigen::Matrix3d& r) {
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

// A z-up box in millimetres (as Blender-side CAD tools write it) becomes a
// y-up box in metres with the same volume.
TEST(ImportMesh, ZUpMillimetresBecomeYUpMetres) {
  TempDir dir;
  const std::filesystem::path file = dir / "zup_mm.obj";
  write_text(file, obj_text(box(V(400, 250, 1700))));
  const ImportedMesh m = import_mesh(file);
  EXPECT_DOUBLE_EQ(m.metres_per_unit, 0.001);
  expect_proper_rotation(m.rotation);
  EXPECT_EQ(m.rotation * V::UnitZ(), V::UnitY());
  EXPECT_EQ(m.rotation * V::UnitX(), V::UnitX());
  EXPECT_TRUE(has_warning(m.warnings, "units guessed: millimetres from a height of 1700"))
      << joined(m.warnings);
  EXPECT_TRUE(has_warning(m.warnings, "up axis guessed: +z")) << joined(m.warnings);
  const V size = mesh_bounds(m.mesh).sizes();
  EXPECT_NEAR(size.x(), 0.4, 1e-12);
  EXPECT_NEAR(size.y(), 1.7, 1e-12);
  EXPECT_NEAR(size.z(), 0.25, 1e-12);
  EXPECT_NEAR(m.check.signed_volume_m3, 0.4 * 0.25 * 1.7, 1e-12);
  EXPECT_TRUE(m.check.closed());
}

TEST(ImportMesh, ExplicitUnitAndAxisWin) {
  TempDir dir;
  const std::filesystem::path file = dir / "cube.obj";
  write_text(file, obj_text(box(V(10, 20, 30))));
  const ImportedMesh m = import_mesh(file, {LengthUnit::kCentimetre, UpAxis::kX});
  EXPECT_DOUBLE_EQ(m.metres_per_unit, 0.01);
  expect_proper_rotation(m.rotation);
  EXPECT_EQ(m.rotation * V::UnitX(), V::UnitY());
  const V size = mesh_bounds(m.mesh).sizes();
  EXPECT_NEAR(size.y(), 0.1, 1e-12);  // the file's x
  EXPECT_NEAR(size.x(), 0.2, 1e-12);
  EXPECT_NEAR(size.z(), 0.3, 1e-12);
  EXPECT_NEAR(m.check.signed_volume_m3, 0.006, 1e-12);
  EXPECT_TRUE(m.warnings.empty()) << joined(m.warnings);

  const ImportedMesh mm = import_mesh(file, {LengthUnit::kMillimetre, UpAxis::kY});
  EXPECT_TRUE(mm.rotation.isIdentity());
  EXPECT_NEAR(mesh_bounds(mm.mesh).sizes().y(), 0.02, 1e-12);
  const ImportedMesh metres = import_mesh(file, {LengthUnit::kMetre, UpAxis::kZ});
  EXPECT_NEAR(metres.check.signed_volume_m3, 6000.0, 1e-9);
}

TEST(ImportMesh, NoHumanHeightMeansMetresWithAWarning) {
  TempDir dir;
  const std::filesystem::path file = dir / "tiny.obj";
  write_text(file, obj_text(box(V(0.01, 0.03, 0.02))));
  const ImportedMesh m = import_mesh(file);
  EXPECT_DOUBLE_EQ(m.metres_per_unit, 1.0);
  EXPECT_TRUE(has_warning(m.warnings, "units unknown: a height of 0.03")) << joined(m.warnings);
}

TEST(ImportMesh, NodeTransformsAreApplied) {
  // A Collada file whose node scales its box by 2 and moves it up by 1.
  TempDir dir;
  const std::filesystem::path obj = dir / "box.obj";
  write_text(obj, obj_text(box(kBodyBox / 2)));
  Assimp::Importer importer;
  const aiScene* read = importer.ReadFile(obj.string(), 0);
  ASSERT_NE(read, nullptr);
  aiScene* scene = importer.GetOrphanedScene();
  scene->mRootNode->mTransformation = aiMatrix4x4(2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 2, 0, 0, 0, 0, 1);
  const std::filesystem::path dae = dir / "moved.dae";
  Assimp::Exporter exporter;
  ASSERT_EQ(exporter.Export(scene, "collada", dae.string()), AI_SUCCESS);
  delete scene;
  const ImportedMesh m = import_mesh(dae);
  const Eigen::AlignedBox3d bounds = mesh_bounds(m.mesh);
  EXPECT_NEAR((bounds.sizes() - kBodyBox).norm(), 0.0, 1e-6);
  EXPECT_NEAR(bounds.min().y(), 1.0, 1e-6);
}

// ---------------------------------------------------------------- repairs and findings

TEST(ImportMesh, InsideOutMeshIsFlippedWithAWarning) {
  TempDir dir;
  TriangleMesh inside_out = box(kBodyBox);
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  const std::filesystem::path file = dir / "inside_out.obj";
  write_text(file, obj_text(inside_out));
  const ImportedMesh m = import_mesh(file);
  EXPECT_TRUE(has_warning(m.warnings, "the winding was inward")) << joined(m.warnings);
  EXPECT_NEAR(m.check.signed_volume_m3, kBodyBox.prod(), 1e-7);  // OBJ read as float
  // Every corner's normal points out of the box.
  for (int i = 0; i < m.mesh.vertex_count(); ++i) {
    const V out = m.mesh.positions[i] - kBodyBox / 2;
    EXPECT_GT(m.mesh.normals[i].dot(out), 0.0) << i;
  }
}

TEST(ImportMesh, HoleIsReportedNotFilled) {
  TempDir dir;
  TriangleMesh open = box(kBodyBox);
  open.triangles.erase(open.triangles.begin() + 3);
  const std::filesystem::path file = dir / "hole.stl";
  write_text(file, stl_text(open));
  const ImportedMesh m = import_mesh(file);
  EXPECT_EQ(m.mesh.triangle_count(), 11);
  EXPECT_EQ(m.check.boundary_edges, 3);
  EXPECT_TRUE(has_warning(m.warnings, "3 boundary edges: the surface has holes"))
      << joined(m.warnings);
}

TEST(ImportMesh, DegenerateTrianglesAreDropped) {
  TempDir dir;
  TriangleMesh m = box(kBodyBox);
  m.positions.push_back(kBodyBox);   // a copy of vertex 7, welded into it
  m.triangles.push_back({7, 8, 0});  // two corners at one place: a line
  const std::filesystem::path file = dir / "degenerate.obj";
  write_text(file, obj_text(m));
  const ImportedMesh imported = import_mesh(file);
  EXPECT_EQ(imported.mesh.triangle_count(), 12);
  EXPECT_EQ(imported.mesh.vertex_count(), 8);
  EXPECT_TRUE(imported.check.closed());
  EXPECT_TRUE(has_warning(imported.warnings, "1 degenerate triangle dropped"))
      << joined(imported.warnings);
}

// ---------------------------------------------------------------- bad files

void expect_input_error(const std::filesystem::path& file, const std::string& text) {
  try {
    import_mesh(file);
    ADD_FAILURE() << "no InputError for " << file;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(ImportMesh, FileWithoutTrianglesIsRefused) {
  TempDir dir;
  const std::filesystem::path points = dir / "points.obj";
  write_text(points, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_input_error(points, "");
  const std::filesystem::path lines = dir / "lines.obj";
  write_text(lines, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
  expect_input_error(lines, "no triangles");
}

TEST(ImportMesh, GarbageIsRefused) {
  TempDir dir;
  std::string bytes(4096, '\0');
  std::mt19937 random(7);
  for (char& c : bytes) c = static_cast<char>(random() & 0xFF);
  for (const char* name : {"garbage.glb", "garbage.fbx", "garbage.obj", "garbage.xyz"}) {
    write_text(dir / name, bytes);
    expect_input_error(dir / name, "");
  }
  expect_input_error(dir / "missing.obj", "no such file");
  expect_input_error(dir.path(), "not a regular file");
}

// A glTF binary whose header claims more than the file holds is refused
// before Assimp reserves what it claims (a 2 GB chunk in 40 bytes took it
// 10 s; found by fuzzing, tests/fuzz/regressions/mesh/huge-chunk.glb).
TEST(ImportMesh, GlbLongerThanItsFileIsRefused) {
  TempDir dir;
  std::string bytes = "glTF";
  for (const std::uint32_t v : {2u, 0x7fffffffu, 0x7ffffff0u}) {
    for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
  }
  bytes += "JSON{\"asset\":{\"version\":\"2.0\"}}";
  write_text(dir / "huge.glb", bytes);
  expect_input_error(dir / "huge.glb", "header claims 2147483647 bytes");
}

// A glTF accessor must start at a multiple of its component size; Assimp
// trusts it, and a misaligned index accessor of a LINE_LOOP primitive made
// it read address 0 (found by fuzzing, kept as
// tests/fuzz/regressions/mesh/misaligned-line-loop-indices.glb). Refused
// first, as a binary and as a .gltf.
TEST(ImportMesh, MisalignedGltfAccessorIsRefused) {
  TempDir dir;
  expect_input_error(std::filesystem::path(TOILE_SOURCE_DIR) /
                         "tests/fuzz/regressions/mesh/misaligned-line-loop-indices.glb",
                     "accessor 1 starts at byte 95 of its buffer, not a multiple of its 4-byte");
  write_text(dir / "bad.gltf",
             R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":8}],)"
             R"("bufferViews":[{"buffer":0,"byteLength":6,"byteOffset":1}],)"
             R"("accessors":[{"bufferView":0,"componentType":5123,"count":3,"type":"SCALAR"}]})");
  expect_input_error(dir / "bad.gltf", "accessor 0 starts at byte 1 of its buffer");
  // The same binary with a key of invalid UTF-8, which Assimp read and crashed on.
  expect_input_error(
      std::filesystem::path(TOILE_SOURCE_DIR) / "tests/fuzz/regressions/mesh/invalid-utf8-json.glb",
      "its JSON does not parse");
}

// Assimp 5.2 closed a LINE_LOOP whose first index pair was out of range
// through a face it never filled (found by fuzzing: a box whose primitive
// lost its POSITION attribute and became a line loop).
TEST(ImportMesh, LineLoopPrimitiveIsRefused) {
  expect_input_error(std::filesystem::path(TOILE_SOURCE_DIR) /
                         "tests/fuzz/regressions/mesh/line-loop-without-positions.glb",
                     "mesh 0 primitive 0 is a LINE_LOOP (mode 2)");
}

// Assimp's PLY reader passes face indices through unchecked.
TEST(ImportMesh, FaceIndexOutOfRangeIsRefused) {
  TempDir dir;
  TriangleMesh m = box(kBodyBox);
  m.triangles[5][1] = 11;
  const std::filesystem::path file = dir / "bad_index.ply";
  write_text(file, ply_text(m));
  expect_input_error(file, "face 5 of mesh '' refers to vertex 11 of 8");
}

TEST(ImportMesh, NonFiniteCoordinateIsRefused) {
  TempDir dir;
  const std::filesystem::path file = dir / "nan.obj";
  write_text(file, "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
  expect_input_error(file, "is not finite");
}

// ---------------------------------------------------------------- writing

/// A body (box with normals and uvs) and a garment (open grid, double sided).
std::vector<NamedMesh> scene_meshes() {
  TriangleMesh body = box(kBodyBox);
  body.normals = vertex_normals(body);
  for (const V& p : body.positions) body.uvs.emplace_back(p.x() / 0.4, p.y() / 1.7);
  NamedMesh garment{"garment", grid(3, 0.6, 1.2), Eigen::Vector4d(0.2, 0.3, 0.7, 1.0), true};
  return {NamedMesh{"body", body}, garment};
}

struct Glb {
  nlohmann::json json;
  std::string bin;
};

std::uint32_t u32_at(const std::string& bytes, std::size_t offset) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + offset, 4);
  return v;
}

/// Parses a GLB container by the spec (§4.4), checking its framing.
Glb parse_glb(const std::string& bytes) {
  Glb glb;
  EXPECT_GE(bytes.size(), 20u);
  EXPECT_EQ(u32_at(bytes, 0), 0x46546C67u);
  EXPECT_EQ(u32_at(bytes, 4), 2u);
  EXPECT_EQ(u32_at(bytes, 8), bytes.size());
  const std::uint32_t json_length = u32_at(bytes, 12);
  EXPECT_EQ(json_length % 4, 0u);
  EXPECT_EQ(u32_at(bytes, 16), 0x4E4F534Au);
  glb.json = nlohmann::json::parse(bytes.substr(20, json_length));
  const std::size_t bin_at = 20 + json_length;
  if (bin_at < bytes.size()) {
    const std::uint32_t bin_length = u32_at(bytes, bin_at);
    EXPECT_EQ(bin_length % 4, 0u);
    EXPECT_EQ(u32_at(bytes, bin_at + 4), 0x004E4942u);
    EXPECT_EQ(bin_at + 8 + bin_length, bytes.size());
    glb.bin = bytes.substr(bin_at + 8, bin_length);
  }
  return glb;
}

TEST(WriteGlb, ContainerAndAccessorsFollowTheSpec) {
  TempDir dir;
  const auto meshes = scene_meshes();
  const std::filesystem::path file = dir / "scene.glb";
  write_glb(file, meshes);
  const Glb glb = parse_glb(read_file(file.string()));
  const nlohmann::json& j = glb.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_EQ(j["meshes"].size(), 2u);
  ASSERT_EQ(j["nodes"].size(), 2u);
  EXPECT_EQ(j["scenes"][0]["nodes"], nlohmann::json({0, 1}));
  EXPECT_EQ((j["buffers"][0]["byteLength"].get<std::size_t>() + 3) / 4 * 4, glb.bin.size());
  for (const auto& view : j["bufferViews"]) {
    EXPECT_EQ(view["byteOffset"].get<std::size_t>() % 4, 0u);
    EXPECT_LE(view["byteOffset"].get<std::size_t>() + view["byteLength"].get<std::size_t>(),
              j["buffers"][0]["byteLength"].get<std::size_t>());
  }
  const auto& body = j["meshes"][0]["primitives"][0];
  EXPECT_EQ(j["meshes"][0]["name"], "body");
  EXPECT_EQ(body["mode"], 4);
  const auto& position = j["accessors"][body["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(position["componentType"], 5126);
  EXPECT_EQ(position["type"], "VEC3");
  EXPECT_EQ(position["count"], 8);
  EXPECT_EQ(position["min"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(position["max"], nlohmann::json({0.4f, 1.7f, 0.25f}));
  const auto& indices = j["accessors"][body["indices"].get<int>()];
  EXPECT_EQ(indices["componentType"], 5125);
  EXPECT_EQ(indices["count"], 36);
  EXPECT_EQ(j["bufferViews"][indices["bufferView"].get<int>()]["target"], 34963);
  const auto& garment_material =
      j["materials"][j["meshes"][1]["primitives"][0]["material"].get<int>()];
  EXPECT_EQ(garment_material["doubleSided"], true);
  EXPECT_EQ(garment_material["pbrMetallicRoughness"]["baseColorFactor"],
            nlohmann::json({0.2, 0.3, 0.7, 1.0}));
  EXPECT_EQ(j["materials"][0]["doubleSided"], false);
}

/// Compares a mesh Assimp read (flags 0: nothing merged or reordered) with
/// the one written, vertex by vertex.
void expect_same_mesh(const aiMesh& read, const TriangleMesh& written, bool flipped_v) {
  ASSERT_EQ(read.mNumVertices, written.positions.size());
  ASSERT_EQ(read.mNumFaces, written.triangles.size());
  for (unsigned i = 0; i < read.mNumVertices; ++i) {
    const V p(read.mVertices[i].x, read.mVertices[i].y, read.mVertices[i].z);
    EXPECT_NEAR((p - written.positions[i]).norm(), 0.0, 1e-6) << i;
    ASSERT_TRUE(read.HasNormals());
    const V n(read.mNormals[i].x, read.mNormals[i].y, read.mNormals[i].z);
    EXPECT_NEAR((n - written.normals[i]).norm(), 0.0, 1e-6) << i;
    ASSERT_TRUE(read.HasTextureCoords(0));
    const double v = flipped_v ? 1.0 - read.mTextureCoords[0][i].y : read.mTextureCoords[0][i].y;
    EXPECT_NEAR(read.mTextureCoords[0][i].x, written.uvs[i].x(), 1e-6) << i;
    EXPECT_NEAR(v, written.uvs[i].y(), 1e-6) << i;
  }
  for (unsigned f = 0; f < read.mNumFaces; ++f) {
    ASSERT_EQ(read.mFaces[f].mNumIndices, 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(static_cast<int>(read.mFaces[f].mIndices[k]), written.triangles[f][k]) << f;
    }
  }
}

TEST(WriteGlb, RoundTripsThroughAssimp) {
  TempDir dir;
  const auto meshes = scene_meshes();
  const std::filesystem::path file = dir / "scene.glb";
  write_glb(file, meshes);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 2u);
  for (unsigned i = 0; i < 2; ++i) {
    EXPECT_EQ(std::string(scene->mMeshes[i]->mName.C_Str()), meshes[i].name);
    // Assimp's glTF reader gives the uvs back in its bottom-left origin.
    expect_same_mesh(*scene->mMeshes[i], meshes[i].mesh, false);
  }
  ASSERT_EQ(scene->mRootNode->mNumChildren, 2u);
  EXPECT_EQ(std::string(scene->mRootNode->mChildren[0]->mName.C_Str()), "body");
  EXPECT_EQ(std::string(scene->mRootNode->mChildren[1]->mName.C_Str()), "garment");

  const ImportedMesh merged = import_mesh(file, {LengthUnit::kMetre, UpAxis::kY});
  EXPECT_EQ(merged.mesh.vertex_count(), 8 + 16);
  EXPECT_EQ(merged.mesh.triangle_count(), 12 + 18);
  EXPECT_EQ(merged.check.components, 2);
  EXPECT_EQ(merged.check.boundary_edges, 12);  // the grid's border
}

TEST(WriteObj, RoundTripsThroughAssimp) {
  TempDir dir;
  const auto meshes = scene_meshes();
  const std::filesystem::path file = dir / "scene.obj";
  write_obj(file, meshes);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, 2u);
  for (unsigned i = 0; i < 2; ++i) {
    const aiMesh& read = *scene->mMeshes[i];
    const TriangleMesh& written = meshes[i].mesh;
    EXPECT_EQ(std::string(read.mName.C_Str()), meshes[i].name);
    // Assimp's OBJ reader gives each face corner its own vertex.
    ASSERT_EQ(read.mNumFaces, written.triangles.size());
    for (unsigned f = 0; f < read.mNumFaces; ++f) {
      ASSERT_EQ(read.mFaces[f].mNumIndices, 3u);
      for (int k = 0; k < 3; ++k) {
        const unsigned r = read.mFaces[f].mIndices[k];
        const int w = written.triangles[f][k];
        EXPECT_NEAR((V(read.mVertices[r].x, read.mVertices[r].y, read.mVertices[r].z) -
                     written.positions[w])
                        .norm(),
                    0.0, 1e-6);
        EXPECT_NEAR(
            (V(read.mNormals[r].x, read.mNormals[r].y, read.mNormals[r].z) - written.normals[w])
                .norm(),
            0.0, 1e-6);
        EXPECT_NEAR(read.mTextureCoords[0][r].x, written.uvs[w].x(), 1e-6);
        EXPECT_NEAR(read.mTextureCoords[0][r].y, written.uvs[w].y(), 1e-6);
      }
    }
  }
  const ImportedMesh merged = import_mesh(file, {LengthUnit::kMetre, UpAxis::kY});
  EXPECT_EQ(merged.mesh.vertex_count(), 8 + 16);
  EXPECT_EQ(merged.mesh.triangle_count(), 12 + 18);
}

TEST(WriteObj, KeepsNineDigitsAndOneTokenNames) {
  TempDir dir;
  TriangleMesh m;
  m.positions = {V(0.123456789, 1.0, -2.5), V(1, 0, 0), V(0, 0, 1)};
  m.triangles = {{0, 1, 2}};
  const NamedMesh named{"left sleeve", m};
  const std::filesystem::path file = dir / "one.obj";
  write_obj(file, std::span(&named, 1));
  const std::string text = read_file(file.string());
  EXPECT_NE(text.find("o left_sleeve\n"), std::string::npos) << text;
  EXPECT_NE(text.find("v 0.123456789 1 -2.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("f 1 2 3\n"), std::string::npos) << text;
}

TEST(WriteMeshes, FailedWriteThrowsAndLeavesNoFile) {
  TempDir dir;
  const auto meshes = scene_meshes();
  write_text(dir / "a_file", "x");
  for (const std::filesystem::path& file :
       {dir / "missing_dir" / "scene.glb", dir / "a_file" / "scene.glb"}) {
    EXPECT_THROW(write_glb(file, meshes), OutputError);
    EXPECT_THROW(write_obj(file.parent_path() / "scene.obj", meshes), OutputError);
  }
  // Only the file made above is there: no temporary or partial file.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(WriteMeshes, InvalidMeshIsRefusedBeforeWriting) {
  TempDir dir;
  NamedMesh empty{"empty", TriangleMesh{}};
  EXPECT_THROW(write_glb(dir / "e.glb", std::span(&empty, 1)), InputError);
  NamedMesh bad{"bad", box(V(1, 1, 1))};
  bad.mesh.triangles[0][0] = 99;
  EXPECT_THROW(write_obj(dir / "b.obj", std::span(&bad, 1)), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "e.glb"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b.obj"));
}

TEST(WriteGlb, NoMeshesIsAValidEmptyScene) {
  TempDir dir;
  const std::filesystem::path file = dir / "empty.glb";
  write_glb(file, {});
  const Glb glb = parse_glb(read_file(file.string()));
  EXPECT_TRUE(glb.bin.empty());
  EXPECT_FALSE(glb.json.contains("buffers"));
  EXPECT_EQ(glb.json["scenes"].size(), 1u);
}

}  // namespace
}  // namespace toile
