#include "toile/pattern/dxf_aama.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include <Eigen/Geometry>
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/piece_role.hpp"

#include "toile/pattern/dxf_document.hpp"
#include "toile/pattern/dxf_geometry.hpp"

namespace toile {
namespace {

// Where AAMA-292 and ASTM D6673 put each kind of geometry.
constexpr const char* kBoundaryLayer = "1";
constexpr const char* kTurnPointLayer = "2";
constexpr const char* kNotchLayer = "4";
constexpr const char* kMirrorLayer = "6";
constexpr const char* kGrainLayer = "7";
constexpr const char* kInternalLayer = "8";
constexpr const char* kDrillLayer = "13";
constexpr const char* kSewLayer = "14";

/// No pattern coordinate is farther from the origin (file units: 10 km in mm).
constexpr double kFarthest = 1e7;

// A block's geometry by meaning, in the file's units.
struct BlockContent {
  const DxfBlock* block = nullptr;
  std::map<std::string, std::string> keys;  ///< annotation "KEY: value", keys upper case
  std::vector<Polyline> boundary, sew, internal;
  std::vector<Vec2> turn_points, drill_holes;
  std::vector<Notch> notches;
  std::optional<std::pair<Vec2, Vec2>> grain, mirror;
};

// An INSERT's placement of its block: scale, rotation, then translation.
struct Placement {
  Vec2 scale{1.0, 1.0};
  double rotation_rad = 0.0;
  Vec2 at = Vec2::Zero();
  Vec2 apply(const Vec2& p) const {
    const Vec2 s(p.x() * scale.x(), p.y() * scale.y());
    const double c = std::cos(rotation_rad), n = std::sin(rotation_rad);
    return at + Vec2(c * s.x() - n * s.y(), n * s.x() + c * s.y());
  }
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

// File units to cm as v · times / over. Millimetres are read exactly as the
// text divided by ten (its decimal exponent lowered by one, then rounded
// once), so that the writer's decimal shift is undone without a rounding.
struct UnitScale {
  double times = 1.0, over = 1.0;
  explicit UnitScale(const std::string& unit)
      : times(unit == "in" ? 2.54 : 1.0), over(unit == "mm" ? 10.0 : 1.0) {}
  double operator()(double v) const { return v * times / over; }
  double coordinate(const DxfGroup& g, const std::string& file, const std::string& entity) const {
    const double v = dxf_number(g, file, entity);  // checks the text
    if (over != 10.0) return (*this)(v);
    std::string text = trimmed(g.value);
    if (const std::size_t e = text.find_first_of("eE"); e != std::string::npos) {
      // The exponent of a finite number: bounded, but it may be written long.
      long long exponent = 0;
      const char* from = text.data() + e + 1 + (text[e + 1] == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(from, text.data() + text.size(), exponent);
      if (ec != std::errc() || v == 0) return v / over;  // 0e999…: plain division
      text = text.substr(0, e) + "e" + std::to_string(exponent - 1);
    } else {
      text += "e-1";
    }
    double cm = v / over;
    const char* begin = text.data() + (text.front() == '+' ? 1 : 0);
    std::from_chars(begin, text.data() + text.size(), cm);
    return cm;
  }
};

class BlockReader {
 public:
  BlockReader(const std::string& file, Placement placement, const UnitScale& scale)
      : file_(file), placement_(placement), scale_(scale) {
    placement_.at = Vec2(scale_(placement_.at.x()), scale_(placement_.at.y()));
  }

  // A length in cm (0 when absent).
  double length(const DxfEntity& e, int code) const {
    const DxfGroup* g = e.find(code);
    return g ? scale_.coordinate(*g, file_, e.type) : 0.0;
  }

  Vec2 point(const DxfEntity& e, int x_code) const {
    const double x = e.number(x_code, file_).value_or(0.0);
    const double y = e.number(x_code + 10, file_).value_or(0.0);
    if (std::abs(x) > kFarthest || std::abs(y) > kFarthest) {
      char at[80];
      std::snprintf(at, sizeof at, "(%.6g, %.6g)", x, y);
      throw InputError(file_ + ":" + std::to_string(e.line) + ": a " + e.type + " at " + at +
                       ", beyond any pattern's size (10 km in mm)");
    }
    return placement_.apply(Vec2(length(e, x_code), length(e, x_code + 10)));
  }

  Polyline polyline(const DxfEntity& e) const {
    Polyline p;
    if (e.type == "LINE") {
      p.points = {point(e, 10), point(e, 11)};
      return p;
    }
    // Group 70 holds flags, a whole number (bit 1: closed).
    const double flags = e.number(70, file_).value_or(0);
    if (!(flags >= 0 && flags <= 65535) || flags != std::floor(flags)) {
      throw InputError(file_ + ":" + std::to_string(e.find(70)->line) + ": group 70 of a " +
                       e.type + " holds its flags, a whole number from 0 to 65535, not " +
                       e.find(70)->value);
    }
    p.closed = (static_cast<int>(flags) & 1) != 0;
    if (e.type == "POLYLINE") {
      for (const DxfEntity& v : e.vertices) p.points.push_back(point(v, 10));
    } else {  // LWPOLYLINE: its vertices are repeated 10/20 groups
      double x = 0;
      bool has_x = false;
      for (const DxfGroup& g : e.groups) {
        const auto cm = [&] {
          if (std::abs(dxf_number(g, file_, e.type)) > kFarthest) {
            throw InputError(file_ + ":" + std::to_string(g.line) + ": an LWPOLYLINE vertex at " +
                             g.value + ", beyond any pattern's size (10 km in mm)");
          }
          return scale_.coordinate(g, file_, e.type);
        };
        if (g.code == 10) {
          x = cm();
          has_x = true;
        } else if (g.code == 20 && has_x) {
          p.points.push_back(placement_.apply(Vec2(x, cm())));
          has_x = false;
        }
      }
    }
    return p;
  }

  static bool is_curve(const DxfEntity& e) {
    return e.type == "POLYLINE" || e.type == "LWPOLYLINE" || e.type == "LINE";
  }

  void annotation(const std::string& text, BlockContent& c) const {
    if (text.empty() || text.front() == '#') return;  // '# n': a grade rule number
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos) return;  // a label (internal lines', …)
    const std::string key = upper(trimmed(std::string_view(text).substr(0, colon)));
    if (!c.keys.count(key)) c.keys[key] = trimmed(std::string_view(text).substr(colon + 1));
  }

  Notch notch(const DxfEntity& e, NotchKind kind) const {
    Notch n;
    n.at_cm = point(e, 10);
    n.kind = kind;
    n.angle_deg = e.number(50, file_).value_or(0.0) + placement_.rotation_rad * 180.0 / M_PI;
    n.depth_cm = length(e, 30);
    n.width_cm = length(e, 39);
    return n;
  }

  BlockContent read(const DxfBlock& block) const {
    BlockContent c;
    c.block = &block;
    static const std::map<std::string, NotchKind> kNotchLayers = {{kNotchLayer, NotchKind::kSlit},
                                                                  {"80", NotchKind::kT},
                                                                  {"81", NotchKind::kCastle},
                                                                  {"82", NotchKind::kCheck},
                                                                  {"83", NotchKind::kU}};
    for (const DxfEntity& e : block.entities) {
      const std::string& layer = e.layer;
      if (e.type == "TEXT" || e.type == "MTEXT") {
        if (const DxfGroup* t = e.find(1)) annotation(t->value, c);
      } else if (is_curve(e) &&
                 (layer == kBoundaryLayer || layer == kSewLayer || layer == kInternalLayer)) {
        (layer == kBoundaryLayer ? c.boundary
         : layer == kSewLayer    ? c.sew
                                 : c.internal)
            .push_back(polyline(e));
      } else if (e.type == "LINE" && (layer == kGrainLayer || layer == kMirrorLayer)) {
        auto& line = layer == kGrainLayer ? c.grain : c.mirror;
        if (!line) line = std::pair{point(e, 10), point(e, 11)};
      } else if (e.type == "POINT" && layer == kTurnPointLayer) {
        c.turn_points.push_back(point(e, 10));
      } else if ((e.type == "POINT" || e.type == "CIRCLE") && layer == kDrillLayer) {
        c.drill_holes.push_back(point(e, 10));
      } else if (e.type == "POINT" && kNotchLayers.count(layer)) {
        c.notches.push_back(notch(e, kNotchLayers.at(layer)));
      }
    }
    return c;
  }

 private:
  const std::string& file_;
  Placement placement_;
  UnitScale scale_;
};

// ---- units ------------------------------------------------------------------

// The stated unit: AAMA's UNITS text, else $INSUNITS (1 in, 4 mm, 5 cm).
std::pair<std::string, std::string> stated_unit(const DxfDocument& doc,
                                                const std::map<std::string, std::string>& style) {
  if (const auto it = style.find("UNITS"); it != style.end()) {
    const std::string u = upper(it->second);
    if (u.rfind("METRIC", 0) == 0) return {"mm", it->second};
    if (u.rfind("ENGLISH", 0) == 0) return {"in", it->second};
  }
  if (const auto it = doc.header.find("$INSUNITS"); it != doc.header.end()) {
    const std::string& v = it->second.value;
    const std::string unit = v == "1" ? "in" : v == "4" ? "mm" : v == "5" ? "cm" : "";
    if (!unit.empty()) return {unit, "$INSUNITS " + v};
  }
  return {"", ""};
}

// The unit the pieces' sizes bear out: the stated one when its largest piece
// is 10 cm to 2.5 m, else the one of mm, cm and inches that makes it so
// (nearest 60 cm, a typical large piece), else the stated one (mm if none).
std::string plausible_unit(const std::string& stated, double largest_extent) {
  const auto fits = [&](const std::string& u) {
    const double cm = UnitScale(u)(largest_extent);
    return cm >= 10.0 && cm <= 250.0;
  };
  if (!stated.empty() && fits(stated)) return stated;
  std::string best;
  for (const char* u : {"mm", "cm", "in"}) {
    if (!fits(u)) continue;
    const auto off = [&](const std::string& v) {
      return std::abs(std::log(UnitScale(v)(largest_extent) / 60.0));
    };
    if (best.empty() || off(u) < off(best)) best = u;
  }
  return !best.empty() ? best : !stated.empty() ? stated : "mm";
}

double extent(const BlockContent& c) {
  Eigen::AlignedBox2d box;
  for (const Polyline& p : c.boundary) {
    for (const Vec2& v : p.points) box.extend(v);
  }
  return box.isEmpty() ? 0.0 : box.sizes().maxCoeff();
}

std::string at_line(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

// ---- pieces -----------------------------------------------------------------

std::pair<int, int> quantities(const std::string& text) {
  // "a,b": a cut as drawn, b cut face down; "a": a as drawn.
  const std::size_t comma = text.find(',');
  const auto whole = [](const std::string& t, int fallback) {
    try {
      std::size_t used = 0;
      const int v = std::stoi(t, &used);
      return v >= 0 && used == t.size() ? v : fallback;
    } catch (const std::exception&) {
      return fallback;
    }
  };
  if (comma == std::string::npos) return {whole(trimmed(text), 1), 0};
  return {whole(trimmed(text.substr(0, comma)), 1), whole(trimmed(text.substr(comma + 1)), 0)};
}

// A piece of a block read in cm.
Piece make_piece(const BlockContent& c, const std::string& where, std::vector<std::string>& notes) {
  Piece p;
  const auto key = [&](const char* name) {
    const auto it = c.keys.find(name);
    return it == c.keys.end() ? std::string() : it->second;
  };
  p.name = !key("PIECE NAME").empty() ? key("PIECE NAME") : c.block->name;
  p.side = piece_role(p.name).side;
  p.material = !key("MATERIAL").empty() ? key("MATERIAL") : key("FABRIC");
  if (const std::string q = key("QUANTITY"); !q.empty()) {
    std::tie(p.quantity, p.quantity_mirrored) = quantities(q);
  }
  p.outline = chain_loop(c.boundary, "boundary", where, notes);
  if (!c.sew.empty()) {
    try {
      std::vector<std::string> sew_notes;
      p.cut_outline = std::move(p.outline);
      p.outline = chain_loop(c.sew, "sew line", where, sew_notes);
      notes.insert(notes.end(), sew_notes.begin(), sew_notes.end());
    } catch (const InputError& e) {
      notes.push_back(std::string(e.what()) + "; the piece is draped on its cut line");
      p.outline = std::move(p.cut_outline);
      p.cut_outline.clear();
    }
  }
  for (auto* loop : {&p.outline, &p.cut_outline}) {
    if (outline_area(*loop) < 0) std::reverse(loop->begin(), loop->end());
  }
  p.notches = c.notches;
  for (const Polyline& l : c.internal) {
    p.internal_lines.push_back(l.points);
    if (l.closed && !l.points.empty()) p.internal_lines.back().push_back(l.points.front());
  }
  p.drill_holes = c.drill_holes;
  if (c.grain) {
    const Vec2 d = c.grain->second - c.grain->first;
    if (d.norm() > 0) p.grain_deg = std::atan2(-d.x(), d.y()) * 180.0 / M_PI;
  }
  std::vector<Vec2> turn_points = c.turn_points;
  if (c.mirror) {
    const Vec2 a = c.mirror->first, b = c.mirror->second;
    // Both the outline and the cut line, or neither.
    std::vector<Vec2> no_points, unfolded_turns = turn_points;
    Piece whole = p, cut;
    cut.outline = p.cut_outline;
    if ((a - b).norm() > 0 && unfold(whole, unfolded_turns, a, b) &&
        (cut.outline.empty() || unfold(cut, no_points, a, b))) {
      p = std::move(whole);
      p.cut_outline = cut.outline;
      turn_points = std::move(unfolded_turns);
    } else {
      notes.push_back(where +
                      ": the mirror line (layer 6) does not run along the boundary, so "
                      "the piece was not unfolded");
    }
  }
  if (p.cut_outline.empty()) p.edges = edges_at(p.outline, turn_points);
  return p;
}

std::map<std::string, Placement> placements(const DxfDocument& doc, const std::string& file) {
  std::map<std::string, Placement> out;
  for (const DxfEntity& e : doc.entities) {
    if (e.type != "INSERT") continue;
    const DxfGroup* name = e.find(2);
    if (!name || out.count(name->value)) continue;
    Placement p;
    p.at = Vec2(e.number(10, file).value_or(0), e.number(20, file).value_or(0));
    p.scale = Vec2(e.number(41, file).value_or(1), e.number(42, file).value_or(1));
    p.rotation_rad = e.number(50, file).value_or(0) * M_PI / 180.0;
    out[name->value] = p;
  }
  return out;
}

// The style's annotation (model space texts, else the first piece's).
std::map<std::string, std::string> style_keys(const DxfDocument& doc,
                                              const std::vector<BlockContent>& blocks,
                                              const std::string& file) {
  BlockContent style;
  const BlockReader reader(file, {}, UnitScale("cm"));
  for (const DxfEntity& e : doc.entities) {
    if (const DxfGroup* t = e.type == "TEXT" ? e.find(1) : nullptr)
      reader.annotation(t->value, style);
  }
  for (const char* k : {"STYLE NAME", "SAMPLE SIZE", "UNITS", "AUTHOR"}) {
    for (const BlockContent& b : blocks) {
      if (!style.keys.count(k) && b.keys.count(k)) style.keys[k] = b.keys.at(k);
    }
  }
  return style.keys;
}

}  // namespace

DxfPattern parse_dxf_aama(std::string_view bytes, const std::string& name) {
  const DxfDocument doc = parse_dxf(bytes, name);
  const std::map<std::string, Placement> placed = placements(doc, name);
  const auto placement_of = [&](const DxfBlock& b) {
    const auto it = placed.find(b.name);
    return it == placed.end() ? Placement{} : it->second;
  };
  std::vector<BlockContent> blocks;
  for (const DxfBlock& b : doc.blocks) {
    // AutoCAD's own blocks (*Model_Space; $Model_Space in R12), and empty ones.
    if (b.entities.empty() || b.name.starts_with('*') || b.name.starts_with('$')) continue;
    // In the file's units, for its keys and sizes; read again in cm below.
    blocks.push_back(BlockReader(name, placement_of(b), UnitScale("cm")).read(b));
    if (blocks.back().boundary.empty()) {
      throw InputError(at_line(name, b.line) + ": block '" + b.name +
                       "' has no boundary (no POLYLINE or LINE on layer 1), so it is no piece");
    }
  }
  if (blocks.empty()) {
    throw InputError(name +
                     ": no piece blocks; not a DXF-AAMA/ASTM pattern file (its pieces "
                     "would be BLOCKs with a boundary on layer 1)");
  }
  DxfPattern out;
  out.encoding = doc.encoding;
  const std::map<std::string, std::string> style = style_keys(doc, blocks, name);
  const auto value = [&](const char* k) {
    const auto it = style.find(k);
    return it == style.end() ? std::string() : it->second;
  };
  out.style = !value("STYLE NAME").empty() ? value("STYLE NAME")
                                           : std::filesystem::path(name).stem().string();
  out.sample_size = value("SAMPLE SIZE");
  const auto [stated, stated_text] = stated_unit(doc, style);
  out.units_stated = stated_text;
  double largest = 0;
  for (const BlockContent& b : blocks) largest = std::max(largest, extent(b));
  // A file Toile wrote states its unit truly, however small its pieces.
  const bool ours = value("AUTHOR") == "Toile";
  out.units = ours && !stated.empty() ? stated : plausible_unit(stated, largest);
  if (out.units != stated) {
    out.notes.push_back(
        name + ": " + (stated.empty() ? "no unit stated" : "the file says " + stated_text) +
        ", but its largest piece (" + std::to_string(largest) + " units) is a garment's size in " +
        out.units + ", so coordinates are read in " + out.units);
  }
  for (const BlockContent& in_file_units : blocks) {
    const DxfBlock& block = *in_file_units.block;
    const BlockContent b = BlockReader(name, placement_of(block), UnitScale(out.units)).read(block);
    const std::string where = at_line(name, block.line) + ": block '" + block.name + "'";
    Piece piece = make_piece(b, where, out.notes);
    const auto size_it = b.keys.find("SIZE");
    const std::string size = size_it != b.keys.end() ? size_it->second : out.sample_size;
    auto g = std::find_if(out.sizes.begin(), out.sizes.end(),
                          [&](const Garment& x) { return x.size == size; });
    if (g == out.sizes.end()) {
      out.sizes.push_back({});
      g = out.sizes.end() - 1;
      g->name = out.style;
      g->size = size;
    }
    if (g->find_piece(piece.name)) piece.name += " (" + b.block->name + ")";
    g->pieces.push_back(std::move(piece));
  }
  validate_garments(out.sizes, name);
  return out;
}

DxfPattern load_dxf_aama(const std::filesystem::path& path) {
  return parse_dxf_aama(read_file(path.string()), path.string());
}

}  // namespace toile
