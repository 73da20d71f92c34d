#include "studio/piece_fabrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <opencv2/imgproc.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/render/scene_renderer.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile::studio {
namespace {

constexpr const char* kFormat = "toile-studio-piece-fabrics";

// A preset's look: its ground colour (sRGB) and weave.
struct Look {
  const char* preset;
  std::array<unsigned char, 3> bgr;
  enum { kPlain, kTwill, kSatin, kKnit } weave;
};
constexpr Look kLooks[] = {
    {"cotton_shirting", {226, 214, 200}, Look::kPlain},
    {"denim", {120, 66, 38}, Look::kTwill},
    {"silk_charmeuse", {160, 196, 222}, Look::kSatin},
    {"jersey_knit", {150, 140, 140}, Look::kKnit},
    {"wool_suiting", {72, 66, 64}, Look::kTwill},
};

}  // namespace

GarmentTexture preset_swatch(const std::string& preset) {
  fabric_preset(preset);  // InputError listing the presets
  const auto it = std::find_if(std::begin(kLooks), std::end(kLooks),
                               [&](const Look& l) { return preset == l.preset; });
  const Look look = it != std::end(kLooks) ? *it : Look{"", {180, 180, 180}, Look::kPlain};
  // 64 px over 2 cm: 16 threads of 4 px each way.
  constexpr int kSide = 64, kThread = 4;
  cv::Mat bgr(kSide, kSide, CV_8UC3);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      const int i = x / kThread, j = y / kThread;
      double shade = 1.0;
      switch (look.weave) {
        case Look::kPlain:  // over one, under one
          shade = (i + j) % 2 ? 0.92 : 1.04;
          break;
        case Look::kTwill:  // diagonal ribs, the weft lighter
          shade = ((i + j) % 4 < 2) ? 0.82 : 1.12;
          break;
        case Look::kSatin:  // long floats: nearly even, a faint sheen line
          shade = ((i * 3 + j) % 8 == 0) ? 0.94 : 1.02;
          break;
        case Look::kKnit:  // columns of loops
          shade = 0.9 + 0.15 * std::abs(std::sin(M_PI * (x % 8) / 8.0 + 0.4 * (y % 6)));
          break;
      }
      for (int k = 0; k < 3; ++k)
        bgr.at<cv::Vec3b>(y, x)[k] =
            cv::saturate_cast<uchar>(look.bgr[static_cast<std::size_t>(k)] * shade);
    }
  }
  return {bgr, 2.0, 2.0};
}

std::string fabric_of(const PieceFabrics& fabrics, const std::string& piece,
                      const std::string& garment_fabric) {
  const auto it = fabrics.find(piece);
  return it != fabrics.end() ? it->second : garment_fabric;
}

std::map<std::string, FabricProperties> piece_physics(const Garment& garment,
                                                      const PieceFabrics& fabrics) {
  std::map<std::string, FabricProperties> physics;
  for (const auto& [piece, preset] : fabrics) {
    if (garment.find_piece(piece)) physics.emplace(piece, fabric_preset(preset));
  }
  return physics;
}

std::vector<render::SceneMesh> split_by_piece(const render::SceneMesh& whole,
                                              const std::vector<int>& piece_of_vertex, int pieces,
                                              const std::vector<Eigen::Vector2d>& uv_of_vertex,
                                              std::vector<std::vector<Eigen::Vector2d>>* uvs_out) {
  const std::size_t n = whole.positions.size() / 3;
  if (piece_of_vertex.size() != n || pieces < 1)
    throw InputError("split_by_piece: one piece per vertex and at least one piece needed");
  std::vector<render::SceneMesh> out(static_cast<std::size_t>(pieces));
  if (uvs_out) uvs_out->assign(static_cast<std::size_t>(pieces), {});
  for (render::SceneMesh& m : out) {
    m.base_color = whole.base_color;
    m.shininess = whole.shininess;
    m.specular = whole.specular;
    m.two_sided = whole.two_sided;
    m.texture = whole.texture;
  }
  // Each piece's own numbering of the vertices it uses.
  std::vector<std::vector<std::uint32_t>> index(static_cast<std::size_t>(pieces));
  constexpr std::uint32_t kNone = ~0u;
  for (std::size_t t = 0; t + 2 < whole.indices.size(); t += 3) {
    int piece = 0;
    for (int k = 0; k < 3; ++k)
      piece = std::max(piece, piece_of_vertex[whole.indices[t + static_cast<std::size_t>(k)]]);
    piece = std::clamp(piece, 0, pieces - 1);
    render::SceneMesh& m = out[static_cast<std::size_t>(piece)];
    std::vector<std::uint32_t>& idx = index[static_cast<std::size_t>(piece)];
    if (idx.empty()) idx.assign(n, kNone);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = whole.indices[t + static_cast<std::size_t>(k)];
      if (idx[v] == kNone) {
        idx[v] = static_cast<std::uint32_t>(m.positions.size() / 3);
        for (int c = 0; c < 3; ++c) {
          m.positions.push_back(whole.positions[3 * v + static_cast<std::size_t>(c)]);
          m.normals.push_back(whole.normals[3 * v + static_cast<std::size_t>(c)]);
          if (!whole.colors.empty())
            m.colors.push_back(whole.colors[3 * v + static_cast<std::size_t>(c)]);
        }
        if (!whole.uvs.empty()) {
          m.uvs.push_back(whole.uvs[2 * v]);
          m.uvs.push_back(whole.uvs[2 * v + 1]);
        }
        if (uvs_out && v < uv_of_vertex.size())
          (*uvs_out)[static_cast<std::size_t>(piece)].push_back(uv_of_vertex[v]);
      }
      m.indices.push_back(idx[v]);
    }
  }
  return out;
}

void apply_texture(render::SceneMesh& mesh, const GarmentTexture& texture,
                   const std::vector<Eigen::Vector2d>& uvs_m) {
  if (texture.bgr.empty() || !(texture.width_cm > 0) || !(texture.height_cm > 0) ||
      uvs_m.size() != mesh.positions.size() / 3)
    return;
  cv::Mat rgba;
  cv::cvtColor(texture.bgr, rgba, cv::COLOR_BGR2RGBA);
  mesh.texture.width = rgba.cols;
  mesh.texture.height = rgba.rows;
  mesh.texture.rgba.assign(rgba.datastart, rgba.dataend);
  mesh.base_color = Eigen::Vector3f::Ones();
  mesh.colors.clear();
  // The uvs are metres of fabric; the texture repeats every uv unit.
  mesh.uvs.clear();
  mesh.uvs.reserve(2 * uvs_m.size());
  for (const Eigen::Vector2d& uv : uvs_m) {
    mesh.uvs.push_back(static_cast<float>(100.0 * uv.x() / texture.width_cm));
    mesh.uvs.push_back(static_cast<float>(100.0 * uv.y() / texture.height_cm));
  }
}

std::filesystem::path piece_fabrics_file(const std::filesystem::path& pattern_file) {
  std::filesystem::path f = pattern_file;
  f += ".fabrics.json";
  return f;
}

void save_piece_fabrics(const std::filesystem::path& file, const PieceFabrics& fabrics) {
  QJsonObject pieces;
  for (const auto& [piece, fabric] : fabrics)
    pieces.insert(QString::fromStdString(piece), QString::fromStdString(fabric));
  QJsonObject root;
  root.insert("format", kFormat);
  root.insert("version", 1);
  root.insert("pieces", pieces);
  write_file_atomically(file, QJsonDocument(root).toJson().toStdString());
}

PieceFabrics load_piece_fabrics(const std::filesystem::path& file) {
  const std::string bytes = read_file(file.string());
  QJsonParseError err{};
  const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())), &err);
  const std::string where = file.string() + ": ";
  if (err.error != QJsonParseError::NoError)
    throw InputError(where + "byte " + std::to_string(err.offset) + ": not JSON (" +
                     err.errorString().toStdString() + ")");
  const QJsonObject root = doc.object();
  if (root.value("format").toString() != kFormat || root.value("version").toInt() != 1)
    throw InputError(where + "expected \"format\": \"" + kFormat + "\" and \"version\": 1");
  if (!root.value("pieces").isObject())
    throw InputError(where + "expected \"pieces\": an object of piece name to fabric preset");
  PieceFabrics out;
  const QJsonObject pieces = root.value("pieces").toObject();
  for (auto it = pieces.begin(); it != pieces.end(); ++it) {
    const std::string fabric = it.value().toString().toStdString();
    try {
      fabric_preset(fabric);
    } catch (const InputError& e) {
      throw InputError(where + "piece '" + it.key().toStdString() + "': " + e.what());
    }
    out[it.key().toStdString()] = fabric;
  }
  return out;
}

}  // namespace toile::studio
