// write_glb and write_obj (mesh_io.hpp). Both build the whole file in memory
// and hand it to write_file_atomically, so a failed write leaves the old
// file (or none). Formats: docs/formats/gltf-obj-output.md.

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile {
namespace {

// GLB stores little-endian numbers; Toile writes them as the host holds them.
static_assert(std::endian::native == std::endian::little, "write_glb assumes a little-endian host");

// glTF 2.0 constants (Khronos glTF 2.0 specification, §3.6 and §5).
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;         // vertex attributes
constexpr int kElementArrayBuffer = 34963;  // indices
constexpr int kTriangles = 4;

/// The mesh checked for writing: valid (validate_mesh) and not empty, with a
/// colour glTF can hold.
void check_for_writing(const std::filesystem::path& file, const NamedMesh& m) {
  const std::string what = file.string() + ": mesh '" + m.name + "'";
  validate_mesh(m.mesh, what);
  if (m.mesh.triangles.empty()) throw InputError(what + ": no triangles to write");
  if (!(m.base_colour.array() >= 0.0).all() || !(m.base_colour.array() <= 1.0).all()) {
    throw InputError(what + ": base colour components must lie in [0, 1]");
  }
}

/// The binary chunk being built, and the bufferViews and accessors that
/// describe it.
class GlbBuffer {
 public:
  /// Appends `values` as one bufferView (4-byte aligned; every component here
  /// is 4 bytes wide, so views need no byteStride) and returns its index.
  template <typename T>
  int add_view(const std::vector<T>& values, int target) {
    static_assert(sizeof(T) == 4);
    const std::size_t offset = bytes_.size();
    bytes_.resize(offset + values.size() * sizeof(T));
    std::memcpy(bytes_.data() + offset, values.data(), values.size() * sizeof(T));
    views_.push_back({{"buffer", 0},
                      {"byteOffset", offset},
                      {"byteLength", values.size() * sizeof(T)},
                      {"target", target}});
    return static_cast<int>(views_.size()) - 1;
  }

  /// A float VECn accessor over a new view; with `min_max`, the
  /// per-component bounds of the float values (required for POSITION).
  int add_floats(const std::vector<float>& values, int n, bool min_max) {
    const std::size_t count = values.size() / static_cast<std::size_t>(n);
    nlohmann::json accessor = {{"bufferView", add_view(values, kArrayBuffer)},
                               {"componentType", kFloat},
                               {"count", count},
                               {"type", "VEC" + std::to_string(n)}};
    if (min_max) {
      std::vector<float> lo(static_cast<std::size_t>(n), std::numeric_limits<float>::max());
      std::vector<float> hi(static_cast<std::size_t>(n), std::numeric_limits<float>::lowest());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t k = i % static_cast<std::size_t>(n);
        lo[k] = std::min(lo[k], values[i]);
        hi[k] = std::max(hi[k], values[i]);
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    accessors_.push_back(std::move(accessor));
    return static_cast<int>(accessors_.size()) - 1;
  }

  int add_indices(const std::vector<std::uint32_t>& indices) {
    accessors_.push_back({{"bufferView", add_view(indices, kElementArrayBuffer)},
                          {"componentType", kUnsignedInt},
                          {"count", indices.size()},
                          {"type", "SCALAR"}});
    return static_cast<int>(accessors_.size()) - 1;
  }

  const std::string& bytes() const { return bytes_; }
  const nlohmann::json& views() const { return views_; }
  const nlohmann::json& accessors() const { return accessors_; }

 private:
  std::string bytes_;
  nlohmann::json views_ = nlohmann::json::array();
  nlohmann::json accessors_ = nlohmann::json::array();
};

void append_u32(std::string& out, std::uint32_t value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  out.append(bytes, 4);
}

/// `name` as one OBJ token: whitespace would end the name early.
std::string obj_name(const std::string& name, std::size_t index) {
  if (name.empty()) return "mesh_" + std::to_string(index);
  std::string token = name;
  std::replace_if(
      token.begin(), token.end(), [](unsigned char c) { return std::isspace(c) != 0; }, '_');
  return token;
}

/// Appends `x` with 9 significant digits (enough to give every float back
/// exactly), in the "C" format whatever the locale.
void append_number(std::string& out, double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), x, std::chars_format::general, 9);
  out.append(buffer, end.ptr);
}

}  // namespace

void write_glb(const std::filesystem::path& file, std::span<const NamedMesh> meshes) {
  for (const NamedMesh& m : meshes) check_for_writing(file, m);

  GlbBuffer buffer;
  nlohmann::json nodes = nlohmann::json::array(), gltf_meshes = nlohmann::json::array(),
                 materials = nlohmann::json::array();
  for (const NamedMesh& m : meshes) {
    const TriangleMesh& mesh = m.mesh;
    const int index = static_cast<int>(gltf_meshes.size());
    std::vector<float> positions;
    positions.reserve(mesh.positions.size() * 3);
    for (const Eigen::Vector3d& p : mesh.positions) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k]));
    }
    nlohmann::json attributes = {{"POSITION", buffer.add_floats(positions, 3, true)}};
    if (!mesh.normals.empty()) {
      // glTF requires unit normals: normalised in double, then rounded.
      std::vector<float> normals;
      normals.reserve(mesh.normals.size() * 3);
      for (const Eigen::Vector3d& n : mesh.normals) {
        const double length = n.norm();
        const Eigen::Vector3d unit =
            length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::UnitY();
        for (int k = 0; k < 3; ++k) normals.push_back(static_cast<float>(unit[k]));
      }
      attributes["NORMAL"] = buffer.add_floats(normals, 3, false);
    }
    if (!mesh.uvs.empty()) {
      // glTF puts the texture origin at the top left (spec §3.7.2.1), Toile
      // and OBJ at the bottom left.
      std::vector<float> uvs;
      uvs.reserve(mesh.uvs.size() * 2);
      for (const Eigen::Vector2d& uv : mesh.uvs) {
        uvs.push_back(static_cast<float>(uv.x()));
        uvs.push_back(static_cast<float>(1.0 - uv.y()));
      }
      attributes["TEXCOORD_0"] = buffer.add_floats(uvs, 2, false);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) {
      for (int v : t) indices.push_back(static_cast<std::uint32_t>(v));
    }
    const int indices_accessor = buffer.add_indices(indices);

    nlohmann::json material = {
        {"pbrMetallicRoughness",
         {{"baseColorFactor",
           {m.base_colour[0], m.base_colour[1], m.base_colour[2], m.base_colour[3]}},
          // Skin and cloth are dielectric and matte; glTF's defaults (1, 1)
          // would make them metal.
          {"metallicFactor", 0.0},
          {"roughnessFactor", 1.0}}},
        {"doubleSided", m.double_sided}};
    if (m.base_colour[3] < 1.0) material["alphaMode"] = "BLEND";
    nlohmann::json gltf_mesh = {{"primitives",
                                 {{{"attributes", attributes},
                                   {"indices", indices_accessor},
                                   {"material", index},
                                   {"mode", kTriangles}}}}};
    nlohmann::json node = {{"mesh", index}};
    if (!m.name.empty()) {
      material["name"] = m.name;
      gltf_mesh["name"] = m.name;
      node["name"] = m.name;
    }
    materials.push_back(std::move(material));
    gltf_meshes.push_back(std::move(gltf_mesh));
    nodes.push_back(std::move(node));
  }

  // The schema forbids empty arrays, so a file without meshes has a scene
  // without nodes and no buffers at all.
  nlohmann::json gltf = {{"asset", {{"version", "2.0"}, {"generator", "Toile"}}},
                         {"scene", 0},
                         {"scenes", nlohmann::json::array({nlohmann::json::object()})}};
  if (!meshes.empty()) {
    std::vector<int> roots(meshes.size());
    for (std::size_t i = 0; i < roots.size(); ++i) roots[i] = static_cast<int>(i);
    gltf["scenes"][0]["nodes"] = roots;
    gltf["nodes"] = std::move(nodes);
    gltf["meshes"] = std::move(gltf_meshes);
    gltf["materials"] = std::move(materials);
    gltf["accessors"] = buffer.accessors();
    gltf["bufferViews"] = buffer.views();
    gltf["buffers"] = {{{"byteLength", buffer.bytes().size()}}};
  }

  // GLB container (spec §4.4): header, JSON chunk padded with spaces, BIN
  // chunk padded with zeros, each chunk's length a multiple of 4.
  std::string json = gltf.dump();
  json.resize((json.size() + 3) / 4 * 4, ' ');
  std::string bin = buffer.bytes();
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw OutputError("cannot write " + file.string() + ": " + std::to_string(total) +
                      " bytes is more than a GLB file can hold (4 GiB)");
  }
  std::string out;
  out.reserve(total);
  append_u32(out, kGlbMagic);
  append_u32(out, kGlbVersion);
  append_u32(out, static_cast<std::uint32_t>(total));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  append_u32(out, kChunkJson);
  out += json;
  if (!bin.empty()) {
    append_u32(out, static_cast<std::uint32_t>(bin.size()));
    append_u32(out, kChunkBin);
    out += bin;
  }
  write_file_atomically(file, out);
}

void write_obj(const std::filesystem::path& file, std::span<const NamedMesh> meshes) {
  for (const NamedMesh& m : meshes) check_for_writing(file, m);

  std::string out = "# Toile mesh: positions in metres, y up, counter-clockwise faces\n";
  // OBJ indices count from 1 over the whole file, not per object.
  std::size_t first_vertex = 1;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const TriangleMesh& mesh = meshes[i].mesh;
    out += "o " + obj_name(meshes[i].name, i) + "\n";
    const auto append_line = [&](const char* tag, const auto& vector) {
      out += tag;
      for (Eigen::Index k = 0; k < vector.size(); ++k) {
        out += ' ';
        append_number(out, vector[k]);
      }
      out += '\n';
    };
    for (const Eigen::Vector3d& p : mesh.positions) append_line("v", p);
    for (const Eigen::Vector2d& uv : mesh.uvs) append_line("vt", uv);
    for (const Eigen::Vector3d& n : mesh.normals) append_line("vn", n);
    const bool uvs = !mesh.uvs.empty(), normals = !mesh.normals.empty();
    for (const auto& t : mesh.triangles) {
      out += 'f';
      for (int v : t) {
        // Positions, uvs and normals are one per vertex, so one index serves
        // all three.
        const std::string index = std::to_string(first_vertex + static_cast<std::size_t>(v));
        out += ' ' + index;
        if (uvs || normals) out += '/' + (uvs ? index : std::string());
        if (normals) out += '/' + index;
      }
      out += '\n';
    }
    first_vertex += mesh.positions.size();
  }
  write_file_atomically(file, out);
}

}  // namespace toile
