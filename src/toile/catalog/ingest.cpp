#include "toile/catalog/ingest.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/pattern_file.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

FileBytes read_whole(const fs::path& path) {
  return {read_file(path.string()), stored_extension(path)};
}

StylePiece measure(const Garment& garment, const Piece& piece) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& p : piece.outline) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  return {garment.name, piece.name, x1 - x0, y1 - y0, std::abs(outline_area(piece.outline))};
}

void add_ref(DocumentRefs& refs, const std::string& role, const std::string& text) {
  if (auto ref = parse_item_ref(text)) refs.refs.emplace_back(role, *ref);
}

// A drape set-up: the choices of `toile drape` (docs/formats/catalog.md).
void read_drape_setup(const std::string& text, const std::string& name, DocumentRefs& refs) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(name + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(name + ": a drape set-up is a JSON object");
  static const std::set<std::string> kText = {"pattern", "garment", "fabric", "body", "avatar"};
  for (const auto& [key, value] : j.items()) {
    if (key == "grid_cm") {
      if (!value.is_number() || !(value.get<double>() > 0)) {
        throw InputError(name + ": grid_cm must be a positive number");
      }
    } else if (kText.contains(key)) {
      if (!value.is_string()) throw InputError(name + ": " + key + " must be a string");
    } else {
      throw InputError(name + ": unknown key '" + key +
                       "' (expected pattern, garment, fabric, body, avatar, grid_cm)");
    }
  }
  refs.type = "drape";
  if (j.contains("pattern")) add_ref(refs, "style", j["pattern"].get<std::string>());
  if (j.contains("fabric")) add_ref(refs, "fabric", j["fabric"].get<std::string>());
  for (const auto& [role, ref] : refs.refs) {
    const Kind expected = role == "style" ? Kind::kStyle : Kind::kFabric;
    if (ref.kind != expected) {
      throw InputError(name + ": " + (role == "style" ? "pattern" : "fabric") + " '" +
                       std::string(to_string(ref.kind)) + ":" + ref.name + "' names a " +
                       std::string(to_string(ref.kind)) + ", not a " +
                       std::string(to_string(expected)));
    }
  }
}

}  // namespace

std::string stored_extension(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".jpeg") return ".jpg";
  if (ext == ".tif") return ".tiff";
  return ext;
}

bool is_image_extension(const std::string& ext) {
  static const std::set<std::string> kImages = {".png", ".jpg", ".bmp", ".tiff", ".webp"};
  return kImages.contains(ext);
}

FileBytes read_image_file(const fs::path& path, cv::Mat& decoded) {
  FileBytes f = read_whole(path);
  if (!is_image_extension(f.ext)) {
    throw InputError(path.string() + ": '" + path.extension().string() +
                     "' is not an image extension (use .png, .jpg, .tif, .bmp or .webp)");
  }
  decoded = decode_image({reinterpret_cast<const unsigned char*>(f.bytes.data()), f.bytes.size()},
                         path.string());
  return f;
}

FileBytes read_style_file(const fs::path& path, StyleData& style) {
  const PatternFile pattern = load_pattern_file(path);
  FileBytes f = read_whole(path);
  style.format = f.ext == ".cloth"                 ? "cloth"
                 : f.ext == ".dxf"                 ? "dxf-aama"
                 : looks_like_garmentcode(f.bytes) ? "garmentcode"
                                                   : "pattern-json";
  style.pieces.clear();
  for (const Garment& g : pattern.pattern.garments) {
    for (const Piece& p : g.pieces) style.pieces.push_back(measure(g, p));
  }
  return f;
}

FileBytes read_document_file(const fs::path& path, DocumentRefs& refs) {
  FileBytes f = read_whole(path);
  refs = {};
  if (f.ext == ".xml") {
    const MappingDocument doc = parse_mapping_document(f.bytes, path.string());
    refs.type = "mapping";
    add_ref(refs, "photo", doc.photo_href);
    for (const FabricRef& fabric : doc.fabrics) add_ref(refs, "fabric", fabric.href);
    return f;
  }
  if (f.ext == ".json") {
    read_drape_setup(f.bytes, path.string(), refs);
    return f;
  }
  throw InputError(path.string() +
                   ": a document is a mapping document (.xml) or a drape set-up (.json)");
}

std::string name_from_file(const fs::path& path, Kind kind) {
  std::string name = path.stem().string();
  for (char& c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '.' && c != '_' && c != '-') c = '-';
  }
  if (name.size() > 90) name.resize(90);  // room for a -N suffix within 100
  if (name.empty() ||
      std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); })) {
    name = std::string(to_string(kind)) + "-" + name;
  }
  return name;
}

void validate_name(const std::string& name) {
  const bool chars_ok = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '.' || c == '_' || c == '-';
  });
  const bool digits =
      std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); });
  if (name.empty() || name.size() > 100 || !chars_ok || digits) {
    throw InputError("name '" + name +
                     "': use 1–100 letters, digits, '.', '_' or '-', not digits alone");
  }
}

std::vector<std::string> normalized_tags(const std::vector<std::string>& tags) {
  std::set<std::string> out;
  for (const std::string& raw : tags) {
    const auto first = raw.find_first_not_of(" \t");
    const auto last = raw.find_last_not_of(" \t");
    const std::string tag =
        first == std::string::npos ? "" : lower(raw.substr(first, last - first + 1));
    const bool bad = std::any_of(tag.begin(), tag.end(),
                                 [](unsigned char c) { return c == ',' || std::iscntrl(c); });
    if (tag.empty() || tag.size() > 64 || bad) {
      throw InputError("tag '" + raw + "': use 1–64 characters without commas");
    }
    out.insert(tag);
  }
  return {out.begin(), out.end()};
}

void validate_fabric_data(const FabricData& fabric, const std::string& what) {
  FabricProperties physics = fabric.physics;
  physics.name = what;
  validate_fabric(physics);
  if (fabric.ppcm && fabric.repeat) {
    throw InputError(what + ": give the ppcm or the repeat size, not both");
  }
  if (fabric.ppcm && !limits::kTexelsPerCm.contains(*fabric.ppcm)) {
    throw InputError(what + ": ppcm must be within [0.001, 10000]");
  }
  if (fabric.repeat && !(fabric.repeat->width_cm > 0 && fabric.repeat->height_cm > 0 &&
                         fabric.repeat->width_cm < 1e5 && fabric.repeat->height_cm < 1e5)) {
    throw InputError(what + ": the repeat size must be positive (cm)");
  }
  if (!std::isfinite(fabric.grain_deg) || std::abs(fabric.grain_deg) > 360.0) {
    throw InputError(what + ": grain direction must be within ±360 degrees");
  }
}

}  // namespace toile::catalog
