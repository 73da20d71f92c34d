// import_mesh (mesh_io.hpp): Assimp reads the file; Toile merges its meshes
// in world space, welds them, and brings them to metres, y up, outward.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/mesh/weld.hpp"

namespace toile {
namespace {

// Larger than any body in any unit: 10⁹ mm is 1,000 km.
constexpr double kMaxCoordinate = 1e9;

/// Every triangle of the file in the file's world space (node transforms
/// applied), before welding: the meshes' vertices side by side.
struct Soup {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) e(r, c) = static_cast<double>(m[r][c]);
  }
  return e;
}

/// Appends the meshes of `node` and its children, each under its
/// accumulated transform. A mesh used by several nodes is added once per use,
/// as the file shows it. A mirroring transform (negative determinant) turns
/// the winding inside out, so its triangles are reversed to stay outward.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             const std::filesystem::path& file, Soup& soup) {
  const Eigen::Matrix4d world = parent * to_eigen(node.mTransformation);
  const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
  const bool mirrored = linear.determinant() < 0.0;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    const int base = static_cast<int>(soup.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector3d local(static_cast<double>(p.x), static_cast<double>(p.y),
                                  static_cast<double>(p.z));
      const Eigen::Vector3d placed = linear * local + world.topRightCorner<3, 1>();
      if (!placed.allFinite()) {
        throw InputError(file.string() + ": vertex " + std::to_string(v) + " of mesh '" +
                         mesh.mName.C_Str() + "' is not finite");
      }
      // No body is a thousand kilometres across in any unit (mm included):
      // such a coordinate is a corrupt file, and the welding grid could not
      // index it.
      if (placed.cwiseAbs().maxCoeff() > kMaxCoordinate) {
        char distance[32];
        std::snprintf(distance, sizeof distance, "%.3g", placed.norm());
        throw InputError(file.string() + ": vertex " + std::to_string(v) + " of mesh '" +
                         mesh.mName.C_Str() + "' lies " + distance +
                         " units from the origin, beyond any body's size");
      }
      soup.positions.push_back(placed);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: no surface
      std::array<int, 3> t{};
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices) {
          throw InputError(file.string() + ": face " + std::to_string(f) + " of mesh '" +
                           mesh.mName.C_Str() + "' refers to vertex " +
                           std::to_string(face.mIndices[k]) + " of " +
                           std::to_string(mesh.mNumVertices));
        }
        t[k] = base + static_cast<int>(face.mIndices[k]);
      }
      if (mirrored) std::swap(t[1], t[2]);
      soup.triangles.push_back(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], world, file, soup);
  }
}

// The alignment of each accessor (see check_gltf_json).
void check_gltf_accessors(const nlohmann::json& gltf, const std::filesystem::path& file) {
  if (!gltf.contains("accessors") || !gltf["accessors"].is_array()) return;
  const nlohmann::json& views =
      gltf.contains("bufferViews") ? gltf["bufferViews"] : nlohmann::json();
  const auto offset_of = [](const nlohmann::json& o) -> std::uint64_t {
    const auto it = o.find("byteOffset");
    return it != o.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : 0;
  };
  for (std::size_t k = 0; k < gltf["accessors"].size(); ++k) {
    const nlohmann::json& a = gltf["accessors"][k];
    if (!a.is_object() || !a.contains("bufferView") || !a["bufferView"].is_number_unsigned() ||
        !a.contains("componentType") || !a["componentType"].is_number_unsigned()) {
      continue;
    }
    const auto view = a["bufferView"].get<std::uint64_t>();
    if (!views.is_array() || view >= views.size() || !views[view].is_object()) continue;
    const auto type = a["componentType"].get<std::uint64_t>();
    const std::uint64_t size = type == 5120 || type == 5121   ? 1
                               : type == 5122 || type == 5123 ? 2
                               : type == 5125 || type == 5126 ? 4
                                                              : 0;
    const std::uint64_t start = offset_of(a) + offset_of(views[view]);
    if (size > 1 && start % size != 0) {
      throw InputError(file.string() + ": a corrupt glTF: accessor " + std::to_string(k) +
                       " starts at byte " + std::to_string(start) +
                       " of its buffer, not a "
                       "multiple of its " +
                       std::to_string(size) + "-byte components");
    }
  }
}

// No LINE_LOOP primitive (see check_gltf_json).
void check_gltf_primitives(const nlohmann::json& gltf, const std::filesystem::path& file) {
  if (!gltf.contains("meshes") || !gltf["meshes"].is_array()) return;
  for (std::size_t m = 0; m < gltf["meshes"].size(); ++m) {
    const nlohmann::json& mesh = gltf["meshes"][m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) {
      continue;
    }
    for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
      const nlohmann::json& primitive = mesh["primitives"][p];
      if (primitive.is_object() && primitive.contains("mode") && primitive["mode"] == 2) {
        throw InputError(file.string() + ": mesh " + std::to_string(m) + " primitive " +
                         std::to_string(p) +
                         " is a LINE_LOOP (mode 2), which the glTF reader cannot read safely; "
                         "a body needs triangles: export it without line loops");
      }
    }
  }
}

// A glTF's JSON, checked where Assimp 5.2's glTF 2 importer trusts it
// (each found by fuzzing: it read address 0).
// - glTF 2.0 (§3.6.2.4) requires an accessor's start (its offset plus its
//   buffer view's) to be a multiple of its component size.
// - A LINE_LOOP primitive whose first index pair is out of range (its
//   indices misaligned, or no POSITION to index) makes the importer close
//   the loop through a face it never filled. Toile reads triangles; line
//   loops are refused whole.
// - JSON that does not parse (invalid UTF-8 included): Assimp's lenient
//   parser read a misaligned file with a corrupt key and crashed as well.
void check_gltf_json(const std::string& json_text, const std::filesystem::path& file) {
  const nlohmann::json gltf = nlohmann::json::parse(json_text, nullptr, false);
  if (gltf.is_discarded()) {
    throw InputError(file.string() + ": a corrupt glTF: its JSON does not parse");
  }
  if (!gltf.is_object()) return;
  check_gltf_accessors(gltf, file);
  check_gltf_primitives(gltf, file);
}

// A glTF file checked before Assimp sees it. A binary's header and chunk
// lengths against the file's size (Assimp reserves what a header claims: a
// 40-byte file claiming a 2 GB chunk took seconds and gigabytes), then its
// JSON chunk (check_gltf_json); a .gltf's JSON.
void check_gltf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 20> head{};
  if (in.read(head.data(), head.size()) && std::string_view(head.data(), 4) == "glTF") {
    const auto u32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (int k = 3; k >= 0; --k) {
        v = (v << 8) | static_cast<unsigned char>(head[at + static_cast<std::size_t>(k)]);
      }
      return v;
    };
    const std::uintmax_t size = std::filesystem::file_size(file);
    const std::uint32_t total = u32(8), chunk = u32(12);
    if (total > size || chunk > size - 20) {
      throw InputError(file.string() + ": a truncated or corrupt glTF binary: its header claims " +
                       std::to_string(total) + " bytes (first chunk " + std::to_string(chunk) +
                       "), the file has " + std::to_string(size));
    }
    if (std::string_view(head.data() + 16, 4) != "JSON") return;
    std::string json(chunk, '\0');
    if (in.read(json.data(), chunk)) check_gltf_json(json, file);
    return;
  }
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".gltf") check_gltf_json(read_file(file.string()), file);
}

Soup read_soup(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file.string() + (std::filesystem::exists(file, ec) ? ": not a regular file"
                                                                        : ": no such file"));
  }
  check_gltf(file);
  Assimp::Importer importer;
  // Only triangulation: welding, normals and merging are Toile's, so that
  // every format gives the same topology.
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(file.string() + ": cannot read as a mesh: " + importer.GetErrorString());
  }
  Soup soup;
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), file, soup);
  if (soup.triangles.empty()) throw InputError(file.string() + ": the file has no triangles");
  return soup;
}

/// The welded mesh of a soup, without triangles that welding collapsed or
/// that have no area, and without vertices no triangle uses.
TriangleMesh weld(const Soup& soup, int& dropped) {
  Eigen::AlignedBox3d bounds;
  for (const auto& t : soup.triangles) {
    for (int v : t) bounds.extend(soup.positions[static_cast<std::size_t>(v)]);
  }
  const Welding welding = weld_by_position(soup.positions, weld_tolerance(bounds));
  std::vector<int> new_index(static_cast<std::size_t>(welding.vertex_count), -1);
  TriangleMesh mesh;
  dropped = 0;
  for (const auto& t : soup.triangles) {
    std::array<int, 3> w{};
    for (int k = 0; k < 3; ++k) w[k] = welding.vertex_of[static_cast<std::size_t>(t[k])];
    const Eigen::Vector3d& a = soup.positions[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = soup.positions[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = soup.positions[static_cast<std::size_t>(t[2])];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || (b - a).cross(c - a).norm() == 0.0) {
      ++dropped;
      continue;
    }
    std::array<int, 3> out{};
    for (int k = 0; k < 3; ++k) {
      int& index = new_index[static_cast<std::size_t>(w[k])];
      if (index < 0) {
        index = mesh.vertex_count();
        mesh.positions.push_back(soup.positions[static_cast<std::size_t>(t[k])]);
      }
      out[k] = index;
    }
    mesh.triangles.push_back(out);
  }
  return mesh;
}

/// Three significant digits, without an exponent for the large numbers that
/// millimetre files have.
std::string three_digits(double x) {
  if (std::abs(x) >= 100.0) return std::to_string(std::llround(x));
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

struct UnitGuess {
  double metres_per_unit;
  const char* name;
};

/// The rotation taking the file's `up` axis (0 x, 1 y, 2 z) to +y, turning
/// about the third axis so that the frame stays right-handed: −90° about x
/// for z up, +90° about z for x up. Written out so that axes stay exact.
Eigen::Matrix3d rotation_to_y_up(int up) {
  Eigen::Matrix3d r;
  if (up == 2) {
    r << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // (x, y, z) → (x, z, −y)
  } else if (up == 0) {
    r << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // (x, y, z) → (−y, x, z)
  } else {
    r.setIdentity();
  }
  return r;
}

}  // namespace

ImportedMesh import_mesh(const std::filesystem::path& file, const ImportOptions& options) {
  ImportedMesh result;
  int dropped = 0;
  TriangleMesh mesh = weld(read_soup(file), dropped);
  if (mesh.triangles.empty()) {
    throw InputError(file.string() + ": every triangle of the file is degenerate");
  }
  const Eigen::Vector3d extent = mesh_bounds(mesh).sizes();

  static constexpr std::array<const char*, 3> kAxisNames{"+x", "+y", "+z"};
  int up = 1;
  switch (options.up) {
    case UpAxis::kX:
      up = 0;
      break;
    case UpAxis::kY:
      up = 1;
      break;
    case UpAxis::kZ:
      up = 2;
      break;
    case UpAxis::kAuto: {
      extent.maxCoeff(&up);
      std::array<int, 3> order{0, 1, 2};
      std::sort(order.begin(), order.end(), [&](int a, int b) { return extent[a] > extent[b]; });
      if (up != 1) {
        result.warnings.push_back(std::string("up axis guessed: ") + kAxisNames[up] +
                                  ", the longest extent");
      }
      if (extent[order[1]] >= 0.9 * extent[order[0]]) {
        result.warnings.push_back(std::string("up axis uncertain: the extents along ") +
                                  kAxisNames[order[0]] + " and " + kAxisNames[order[1]] +
                                  " differ by less than 10%");
      }
      break;
    }
  }
  result.rotation = rotation_to_y_up(up);

  // A standing person's height, or a T-pose's arm span (as long): either
  // tells the unit, whichever axis is up.
  const double height = extent.maxCoeff();  // file units
  switch (options.unit) {
    case LengthUnit::kMetre:
      result.metres_per_unit = 1.0;
      break;
    case LengthUnit::kCentimetre:
      result.metres_per_unit = 0.01;
      break;
    case LengthUnit::kMillimetre:
      result.metres_per_unit = 0.001;
      break;
    case LengthUnit::kAuto: {
      // The factors are ten apart and 2.6 / 0.5 < 10, so at most one fits.
      static constexpr std::array<UnitGuess, 4> kUnits{
          {{1.0, "metres"}, {0.1, "decimetres"}, {0.01, "centimetres"}, {0.001, "millimetres"}}};
      const auto fit = std::find_if(kUnits.begin(), kUnits.end(), [&](const UnitGuess& u) {
        return height * u.metres_per_unit >= 0.5 && height * u.metres_per_unit <= 2.6;
      });
      if (fit == kUnits.end()) {
        result.warnings.push_back("units unknown: a height of " + three_digits(height) +
                                  " is no human height in m, dm, cm or mm; metres assumed");
      } else {
        result.metres_per_unit = fit->metres_per_unit;
        if (fit->metres_per_unit != 1.0) {
          result.warnings.push_back(std::string("units guessed: ") + fit->name +
                                    " from a height of " + three_digits(height));
        }
      }
      break;
    }
  }
  for (Eigen::Vector3d& p : mesh.positions) p = result.rotation * (result.metres_per_unit * p);

  if (dropped > 0) {
    result.warnings.push_back(std::to_string(dropped) +
                              (dropped == 1 ? " degenerate triangle" : " degenerate triangles") +
                              " dropped");
  }
  result.check = check_mesh(mesh);
  if (result.check.signed_volume_m3 < 0.0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    result.warnings.push_back("the winding was inward (volume " +
                              three_digits(result.check.signed_volume_m3) +
                              " m³): every triangle flipped");
    result.check = check_mesh(mesh);
  }
  const std::vector<std::string> topology = mesh_warnings(result.check);
  result.warnings.insert(result.warnings.end(), topology.begin(), topology.end());
  mesh.normals = vertex_normals(mesh);
  result.mesh = std::move(mesh);
  return result;
}

}  // namespace toile
