#include "toile/pattern/dxf_aama.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <Eigen/Geometry>
#include "toile/error.hpp"
#include "toile/file_io.hpp"

#include "toile/pattern/dxf_document.hpp"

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

/// Boundary segments join, and a boundary closes, within this (cm).
constexpr double kJoinCm = 0.05;
/// No pattern coordinate is farther from the origin (file units: 10 km in mm).
constexpr double kFarthest = 1e7;

struct Polyline {
  std::vector<Vec2> points;
  bool closed = false;
  int line = 0;
};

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

class BlockReader {
 public:
  BlockReader(const std::string& file, Placement placement) : file_(file), placement_(placement) {}

  Vec2 point(const DxfEntity& e, int x_code) const {
    const double x = e.number(x_code, file_).value_or(0.0);
    const double y = e.number(x_code + 10, file_).value_or(0.0);
    if (std::abs(x) > kFarthest || std::abs(y) > kFarthest) {
      char at[80];
      std::snprintf(at, sizeof at, "(%.6g, %.6g)", x, y);
      throw InputError(file_ + ":" + std::to_string(e.line) + ": a " + e.type + " at " + at +
                       ", beyond any pattern's size (10 km in mm)");
    }
    return placement_.apply(Vec2(x, y));
  }

  Polyline polyline(const DxfEntity& e) const {
    Polyline p;
    p.line = e.line;
    if (e.type == "LINE") {
      p.points = {point(e, 10), point(e, 11)};
      return p;
    }
    p.closed = (static_cast<int>(e.number(70, file_).value_or(0)) & 1) != 0;
    if (e.type == "POLYLINE") {
      for (const DxfEntity& v : e.vertices) p.points.push_back(point(v, 10));
    } else {  // LWPOLYLINE: its vertices are repeated 10/20 groups
      std::optional<double> x;
      for (const DxfGroup& g : e.groups) {
        if (g.code == 10) {
          x = dxf_number(g, file_, e.type);
        } else if (g.code == 20 && x) {
          p.points.push_back(placement_.apply(Vec2(*x, dxf_number(g, file_, e.type))));
          x.reset();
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
    n.at_cm = point(e, 10);  // scaled to cm later
    n.kind = kind;
    n.angle_deg = e.number(50, file_).value_or(0.0) + placement_.rotation_rad * 180.0 / M_PI;
    n.depth_cm = e.number(30, file_).value_or(0.0);
    n.width_cm = e.number(39, file_).value_or(0.0);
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
};

// ---- units ------------------------------------------------------------------

double cm_per(const std::string& unit) {
  return unit == "mm" ? 0.1 : unit == "in" ? 2.54 : 1.0;
}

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
    const double cm = largest_extent * cm_per(u);
    return cm >= 10.0 && cm <= 250.0;
  };
  if (!stated.empty() && fits(stated)) return stated;
  std::string best;
  for (const char* u : {"mm", "cm", "in"}) {
    if (!fits(u)) continue;
    const auto off = [&](const std::string& v) {
      return std::abs(std::log(largest_extent * cm_per(v) / 60.0));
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

// ---- geometry ---------------------------------------------------------------

std::string at_line(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

std::string mm_text(double cm) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f mm", 10.0 * cm);
  return t;
}

// Segments joined end to end into one closed loop (cm); the largest, when
// several closed polylines are given. `what`: "boundary", "sew line".
std::vector<Vec2> chain_loop(std::vector<Polyline> segments, const std::string& what,
                             const std::string& where, std::vector<std::string>& notes) {
  for (Polyline& s : segments) {
    // A closing vertex repeated.
    if (s.points.size() > 2 && (s.points.front() - s.points.back()).norm() <= kJoinCm) {
      s.points.pop_back();
      s.closed = true;
    }
  }
  std::vector<const Polyline*> closed;
  for (const Polyline& s : segments) {
    if (s.closed && s.points.size() >= 3) closed.push_back(&s);
  }
  if (!closed.empty()) {
    const auto largest = *std::max_element(closed.begin(), closed.end(), [](auto* a, auto* b) {
      return std::abs(outline_area(a->points)) < std::abs(outline_area(b->points));
    });
    if (segments.size() > 1) {
      notes.push_back(where + ": " + std::to_string(segments.size() - 1) + " more " + what +
                      " polyline(s) beside the closed one, left out");
    }
    return largest->points;
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<Vec2> loop = segments.front().points;
  used[0] = true;
  for (;;) {
    int best = -1;
    bool reversed = false;
    double best_gap = kJoinCm;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (used[k] || segments[k].points.empty()) continue;
      const double to_front = (segments[k].points.front() - loop.back()).norm();
      const double to_back = (segments[k].points.back() - loop.back()).norm();
      if (std::min(to_front, to_back) <= best_gap) {
        best = static_cast<int>(k);
        reversed = to_back < to_front;
        best_gap = std::min(to_front, to_back);
      }
    }
    if (best < 0) break;
    used[static_cast<std::size_t>(best)] = true;
    std::vector<Vec2> next = segments[static_cast<std::size_t>(best)].points;
    if (reversed) std::reverse(next.begin(), next.end());
    loop.insert(loop.end(), next.begin() + 1, next.end());
  }
  const double gap = (loop.front() - loop.back()).norm();
  if (gap > kJoinCm) {
    char end[80];
    std::snprintf(end, sizeof end, "(%.6g, %.6g) cm", loop.back().x(), loop.back().y());
    throw InputError(where + ": the " + what + " does not close: it ends at " + end + ", " +
                     mm_text(gap) + " from where it starts, and no segment continues it");
  }
  loop.pop_back();
  if (loop.size() < 3) {
    throw InputError(where + ": the " + what +
                     " has fewer than three points, so it encloses "
                     "nothing");
  }
  const auto left = std::count(used.begin(), used.end(), false);
  if (left > 0) {
    notes.push_back(where + ": " + std::to_string(left) + " " + what +
                    " segment(s) not on the closed loop, left out");
  }
  return loop;
}

Vec2 reflect(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  const Vec2 foot = a + (p - a).dot(d) * d;
  return 2.0 * foot - p;
}

double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  const Vec2 r = p - a;
  return std::abs(r.x() * d.y() - r.y() * d.x());
}

// A half piece unfolded about its mirror line (a fold: "cut on fold"): the
// outline off the line, then its reflection back; marks reflected too.
bool unfold(Piece& p, std::vector<Vec2>& turn_points, const Vec2& a, const Vec2& b) {
  const int n = static_cast<int>(p.outline.size());
  std::vector<bool> on(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    on[static_cast<std::size_t>(i)] =
        distance_to_line(p.outline[static_cast<std::size_t>(i)], a, b) <= kJoinCm;
  }
  // The fold is one run of vertices on the line: from `first` to `last`.
  int last = -1;
  for (int i = 0; i < n; ++i) {
    if (on[static_cast<std::size_t>(i)] && !on[static_cast<std::size_t>((i + 1) % n)]) {
      if (last >= 0) return false;  // the line touches the outline in two places
      last = i;
    }
  }
  if (last < 0) return false;
  int first = last;
  while (on[static_cast<std::size_t>((first - 1 + n) % n)] && (first - 1 + n) % n != last) {
    first = (first - 1 + n) % n;
  }
  if (first == last) return false;  // the line only touches a corner
  std::vector<Vec2> half;           // last … first, off the line between
  for (int i = last;; i = (i + 1) % n) {
    half.push_back(p.outline[static_cast<std::size_t>(i)]);
    if (i == first) break;
  }
  std::vector<Vec2> full = half;
  for (auto it = half.rbegin() + 1; it + 1 != half.rend(); ++it) full.push_back(reflect(*it, a, b));
  p.outline = std::move(full);
  const auto mirror_points = [&](std::vector<Vec2>& points) {
    const std::size_t count = points.size();
    for (std::size_t k = 0; k < count; ++k) {
      if (distance_to_line(points[k], a, b) > kJoinCm) points.push_back(reflect(points[k], a, b));
    }
  };
  mirror_points(p.drill_holes);
  mirror_points(turn_points);
  const std::size_t notches = p.notches.size();
  for (std::size_t k = 0; k < notches; ++k) {
    if (distance_to_line(p.notches[k].at_cm, a, b) <= kJoinCm) continue;
    Notch m = p.notches[k];
    m.at_cm = reflect(m.at_cm, a, b);
    const double line_deg = std::atan2((b - a).y(), (b - a).x()) * 180.0 / M_PI;
    m.angle_deg = 2.0 * line_deg - m.angle_deg;
    p.notches.push_back(m);
  }
  const std::size_t lines = p.internal_lines.size();
  for (std::size_t k = 0; k < lines; ++k) {
    std::vector<Vec2> m;
    for (const Vec2& v : p.internal_lines[k]) m.push_back(reflect(v, a, b));
    p.internal_lines.push_back(std::move(m));
  }
  return true;
}

// Edges e1, e2, … between the outline vertices at turn points, in outline
// order.
std::vector<NamedEdge> edges_at(const std::vector<Vec2>& outline,
                                const std::vector<Vec2>& turn_points) {
  std::vector<int> corners;
  for (const Vec2& t : turn_points) {
    int best = 0;
    for (int i = 1; i < static_cast<int>(outline.size()); ++i) {
      if ((outline[static_cast<std::size_t>(i)] - t).squaredNorm() <
          (outline[static_cast<std::size_t>(best)] - t).squaredNorm()) {
        best = i;
      }
    }
    if ((outline[static_cast<std::size_t>(best)] - t).norm() <= kJoinCm) corners.push_back(best);
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<NamedEdge> edges;
  if (corners.size() < 2) return edges;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    edges.push_back({"e" + std::to_string(k + 1), {corners[k], corners[(k + 1) % corners.size()]}});
  }
  return edges;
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

std::vector<Polyline> scaled(std::vector<Polyline> lines, double k) {
  for (Polyline& l : lines) {
    for (Vec2& v : l.points) v *= k;
  }
  return lines;
}

Piece make_piece(const BlockContent& c, double k, const std::string& where,
                 std::vector<std::string>& notes) {
  Piece p;
  const auto key = [&](const char* name) {
    const auto it = c.keys.find(name);
    return it == c.keys.end() ? std::string() : it->second;
  };
  p.name = !key("PIECE NAME").empty() ? key("PIECE NAME") : c.block->name;
  p.material = !key("MATERIAL").empty() ? key("MATERIAL") : key("FABRIC");
  if (const std::string q = key("QUANTITY"); !q.empty()) {
    std::tie(p.quantity, p.quantity_mirrored) = quantities(q);
  }
  p.outline = chain_loop(scaled(c.boundary, k), "boundary", where, notes);
  if (!c.sew.empty()) {
    try {
      std::vector<std::string> sew_notes;
      p.cut_outline = std::move(p.outline);
      p.outline = chain_loop(scaled(c.sew, k), "sew line", where, sew_notes);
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
  for (const Notch& n : c.notches) {
    Notch m = n;
    m.at_cm *= k;
    m.depth_cm *= k;
    m.width_cm *= k;
    p.notches.push_back(m);
  }
  for (const Polyline& l : scaled(c.internal, k)) {
    p.internal_lines.push_back(l.points);
    if (l.closed && !l.points.empty()) p.internal_lines.back().push_back(l.points.front());
  }
  for (const Vec2& v : c.drill_holes) p.drill_holes.push_back(k * v);
  if (c.grain) {
    const Vec2 d = c.grain->second - c.grain->first;
    if (d.norm() > 0) p.grain_deg = std::atan2(-d.x(), d.y()) * 180.0 / M_PI;
  }
  std::vector<Vec2> turn_points;
  for (const Vec2& t : c.turn_points) turn_points.push_back(k * t);
  if (c.mirror) {
    const Vec2 a = k * c.mirror->first, b = k * c.mirror->second;
    std::vector<Vec2> no_points;
    const bool cut_ok = p.cut_outline.empty() || [&] {
      Piece cut;
      cut.outline = p.cut_outline;
      if (!unfold(cut, no_points, a, b)) return false;
      p.cut_outline = cut.outline;
      return true;
    }();
    if ((a - b).norm() == 0 || !cut_ok || !unfold(p, turn_points, a, b)) {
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
  const BlockReader reader(file, {});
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
  std::vector<BlockContent> blocks;
  for (const DxfBlock& b : doc.blocks) {
    // AutoCAD's own blocks (*Model_Space; $Model_Space in R12), and empty ones.
    if (b.entities.empty() || b.name.starts_with('*') || b.name.starts_with('$')) continue;
    const auto it = placed.find(b.name);
    blocks.push_back(BlockReader(name, it == placed.end() ? Placement{} : it->second).read(b));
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
  for (const BlockContent& b : blocks) {
    const std::string where = at_line(name, b.block->line) + ": block '" + b.block->name + "'";
    Piece piece = make_piece(b, cm_per(out.units), where, out.notes);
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
  for (const Garment& g : out.sizes) {
    try {
      validate_garment(g, std::numeric_limits<double>::infinity());
    } catch (const InputError& e) {
      throw InputError(name + ": " + e.what());
    }
  }
  return out;
}

DxfPattern load_dxf_aama(const std::filesystem::path& path) {
  return parse_dxf_aama(read_file(path.string()), path.string());
}

}  // namespace toile
