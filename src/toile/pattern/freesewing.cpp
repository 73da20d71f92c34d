#include "toile/pattern/freesewing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/dxf_geometry.hpp"
#include "toile/pattern/json_reader.hpp"
#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace {

using Range = JsonValue::Range;
constexpr Range kCoordinateMm{-1e6, 1e6};  ///< ±1 km

// FreeSewing's frame (mm, SVG's y down) to Toile's (cm, y up).
Vec2 to_cm(const Vec2& mm) {
  return {mm.x() / 10.0, -mm.y() / 10.0};
}

// A path's ops (move, line, curve with cp1 and cp2, close) as a polyline in
// cm, curves flattened; `closed` when it ends where it starts (or closes).
std::vector<Vec2> path_points(const JsonValue& ops, bool* closed = nullptr) {
  if (closed) *closed = false;
  std::vector<Vec2> points;
  for (const JsonValue& op : ops.elements("an array of path operations {type, to, cp1, cp2}")) {
    const std::string type = op.get("type", "the operation: move, line, curve or close").string();
    if (type == "close") {
      if (closed) *closed = true;
      continue;
    }
    const Vec2 to = to_cm(op.get("to", "its end point [x, y] (mm)").vec2("[x, y]", kCoordinateMm));
    if (type == "curve" && !points.empty()) {
      const Vec2 c1 = to_cm(op.get("cp1", "its first control point").vec2("[x, y]", kCoordinateMm));
      const Vec2 c2 =
          to_cm(op.get("cp2", "its second control point").vec2("[x, y]", kCoordinateMm));
      const std::vector<Vec2> flat = flatten_cubic(points.back(), c1, c2, to, kCurveToleranceCm);
      points.insert(points.end(), flat.begin(), flat.end());
    } else if (type == "move" || type == "line" || type == "curve") {
      points.push_back(to);
    } else {
      op.get("type", "").fail("unknown path operation '" + type + "' (move, line, curve, close)");
    }
  }
  // A closing point repeated, and consecutive repeats.
  points.erase(std::unique(points.begin(), points.end(),
                           [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-9; }),
               points.end());
  if (points.size() > 1 && (points.front() - points.back()).norm() < kJoinCm) {
    points.pop_back();
    if (closed) *closed = true;
  }
  if (outline_area(points) < 0) std::reverse(points.begin(), points.end());
  return points;
}

// What the SVG says of one part.
struct PartMarks {
  std::vector<Vec2> notches;                         ///< cm
  std::optional<std::pair<Vec2, Vec2>> fold, grain;  ///< cm
  int cut = 1;
};

// The first and last point of an SVG path's `d` (FreeSewing writes M and L
// with absolute coordinates for its fold and grain lines).
std::optional<std::pair<Vec2, Vec2>> ends_of(const char* d) {
  // Its numbers, read one after another (no regex: a long run of digits
  // would recurse as deep as it is long).
  std::vector<double> v;
  for (const char* at = d; *at;) {
    char* end = nullptr;
    const double x = std::strtod(at, &end);  // no throw: HUGE_VAL
    if (end == at) {
      ++at;  // a command letter, a comma, a space
      continue;
    }
    if (!std::isfinite(x) || std::abs(x) > 1e7) return std::nullopt;
    v.push_back(x);
    at = end;
  }
  if (v.size() < 4) return std::nullopt;
  return std::pair{to_cm({v[0], v[1]}), to_cm({v[v.size() - 2], v[v.size() - 1]})};
}

// The N of "plugin-annotations:cut,N" in a part's text, 1 when none.
int cut_count(const std::string& text) {
  constexpr std::string_view kCut = "plugin-annotations:cut,";
  const std::size_t at = text.find(kCut);
  if (at == std::string::npos) return 1;
  int n = 1;
  const char* from = text.data() + at + kCut.size();
  std::from_chars(from, text.data() + text.size(), n);  // no digits, too many: 1
  return std::clamp(n, 1, 100);
}

PartMarks marks_of(const pugi::xml_node& group) {
  PartMarks m;
  for (const pugi::xpath_node& x : group.select_nodes(".//use")) {
    const std::string href = x.node().attribute("xlink:href").value();
    if (href == "#notch" || href == "#bnotch") {
      m.notches.push_back(
          to_cm({x.node().attribute("x").as_double(), x.node().attribute("y").as_double()}));
    }
  }
  for (const pugi::xpath_node& x : group.select_nodes(".//path[@marker-start]")) {
    const std::string marker = x.node().attribute("marker-start").value();
    const bool fold = marker.find("cutonfold") != std::string::npos;
    if (!fold && marker.find("grainline") == std::string::npos) continue;
    auto& line = fold ? m.fold : m.grain;
    if (!line) line = ends_of(x.node().attribute("d").value());
  }
  std::string text;
  for (const pugi::xpath_node& x : group.select_nodes(".//text()")) text += x.node().value();
  m.cut = cut_count(text);
  return m;
}

// Every part's marks, by part name ("teagan.front"): the groups
// `fs-stack-<stack>-part-<part>`.
std::map<std::string, PartMarks> svg_marks(std::string_view svg, const std::string& name) {
  std::map<std::string, PartMarks> out;
  if (svg.empty()) return out;
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_buffer(svg.data(), svg.size());
  if (!r) {
    throw InputError(name + ": the SVG beside it does not parse: " + r.description() + " at byte " +
                     std::to_string(r.offset));
  }
  for (const pugi::xpath_node& x : doc.select_nodes("//g[@id]")) {
    const std::string id = x.node().attribute("id").value();
    const std::size_t at = id.find("-part-");
    if (id.rfind("fs-stack-", 0) != 0 || at == std::string::npos) continue;
    out[id.substr(at + 6)] = marks_of(x.node());
  }
  return out;
}

Piece mirrored(Piece p) {
  for (auto* loop : {&p.outline, &p.cut_outline}) {
    for (Vec2& v : *loop) v.x() = -v.x();
    std::reverse(loop->begin(), loop->end());
  }
  for (Notch& n : p.notches) {
    n.at_cm.x() = -n.at_cm.x();
    n.angle_deg = 180.0 - n.angle_deg;
  }
  p.grain_deg = -p.grain_deg;
  return p;
}

// A part as its pieces: one (unfolded if cut on the fold) or, cut twice, a
// right and a left one.
std::vector<Piece> part_pieces(const std::string& part, const JsonValue& paths,
                               const PartMarks& marks, const std::string& name,
                               std::vector<std::string>& notes) {
  Piece p;
  p.name = part.substr(part.find('.') == std::string::npos ? 0 : part.find('.') + 1);
  p.side = piece_role(p.name).side;
  if (const auto seam = paths.find("seam")) {
    bool closed = false;
    p.outline = path_points(*seam, &closed);
    if (!closed && p.outline.size() >= 3) {
      notes.push_back(name + ": part '" + part +
                      "': its seam path does not close; closed straight");
    }
  }
  if (const auto sa = paths.find("sa")) {
    // A cut line all round: closed, or from the fold back to it.
    bool closed = false;
    p.cut_outline = path_points(*sa, &closed);
    const auto on_fold = [&](const Vec2& v) {
      return marks.fold && distance_to_line(v, marks.fold->first, marks.fold->second) <= kJoinCm;
    };
    if (!closed && !(p.cut_outline.size() > 2 && on_fold(p.cut_outline.front()) &&
                     on_fold(p.cut_outline.back()))) {
      if (!p.outline.empty()) {
        notes.push_back(name + ": part '" + part +
                        "': its seam allowance runs along part of the outline only (bound "
                        "edges have none), so no cut line is kept");
      }
      p.cut_outline.clear();
    }
  }
  if (p.outline.empty()) {
    p.outline = std::move(p.cut_outline);
    p.cut_outline.clear();
    notes.push_back(name + ": part '" + part + "' has no seam path; its cut line is its outline");
  }
  if (p.outline.size() < 3) paths.fail("part '" + part + "' has no closed seam or sa path");
  for (const Vec2& n : marks.notches) p.notches.push_back({n, 0.0, NotchKind::kSlit, 0.0, 0.0});
  if (marks.grain || marks.fold) {
    const auto& [a, b] = marks.grain ? *marks.grain : *marks.fold;
    if ((b - a).norm() > 0) p.grain_deg = std::atan2(-(b - a).x(), (b - a).y()) * 180.0 / M_PI;
  }
  if (marks.fold) {
    std::vector<Vec2> no_points;
    Piece whole = p, cut;
    cut.outline = p.cut_outline;
    const auto [a, b] = *marks.fold;
    if (unfold(whole, no_points, a, b) && (cut.outline.empty() || unfold(cut, no_points, a, b))) {
      p = std::move(whole);
      p.cut_outline = cut.outline;
    } else {
      notes.push_back(name + ": part '" + part +
                      "' is cut on the fold, but its fold line does not run along its seam line; "
                      "left as drawn");
    }
  }
  if (marks.cut < 2 || marks.fold) {
    p.quantity = marks.cut;
    return {p};
  }
  Piece left = mirrored(p);
  p.name += " right";
  left.name += " left";
  p.quantity = (marks.cut + 1) / 2;  // an odd count: the one more as drawn
  left.quantity = marks.cut / 2;
  return {p, left};
}

}  // namespace

bool looks_like_freesewing(std::string_view text) {
  try {
    const auto j = nlohmann::json::parse(text);
    return j.is_object() && j.contains("design") && j.contains("parts") && j["parts"].is_object();
  } catch (const std::exception&) {
    return false;
  }
}

Pattern import_freesewing(std::string_view parts_json, std::string_view svg_text,
                          const std::string& name, std::vector<std::string>* notes) {
  std::vector<std::string> dropped;
  const nlohmann::ordered_json doc = parse_json_text(parts_json, name);
  const JsonValue root(name, doc, "");
  root.expect(doc.is_object(), "a FreeSewing parts file {\"design\": …, \"parts\": {…}}");
  if (const auto units = root.find("units")) units->expect(units->j() == "mm", "\"mm\"");
  const std::map<std::string, PartMarks> marks = svg_marks(svg_text, name);
  Garment g;
  g.name = root.get("design", "the design's name (a string)").string();
  if (const auto model = root.find("measurements_model")) g.size = model->string();
  const JsonValue parts = root.get("parts", "the parts, an object");
  parts.expect(parts.j().is_object() && !parts.j().empty(), "a non-empty object of parts");
  for (auto it = parts.j().begin(); it != parts.j().end(); ++it) {
    const JsonValue part = parts.get(it.key(), "a part {paths}");
    const auto m = marks.find(it.key());
    for (Piece& p : part_pieces(it.key(), part.get("paths", "the part's paths {seam, sa}"),
                                m == marks.end() ? PartMarks{} : m->second, name, dropped)) {
      g.pieces.push_back(std::move(p));
    }
  }
  if (const auto mm = root.find("measurements_mm"); mm && mm->j().is_object()) {
    std::string line = name + ": drafted for " + g.size + " (";
    for (const char* k : {"chest", "waist", "hips", "seat"}) {
      if (mm->j().contains(k) && mm->j()[k].is_number()) {
        char t[40];
        std::snprintf(t, sizeof t, "%s%s %.1f cm", line.back() == '(' ? "" : ", ", k,
                      mm->j()[k].get<double>() / 10.0);
        line += t;
      }
    }
    dropped.push_back(line + "; " + std::to_string(mm->j().size()) + " measurements in all)");
  }
  validate_garments({g}, name);
  if (notes) notes->insert(notes->end(), dropped.begin(), dropped.end());
  return {{g}};
}

Pattern load_freesewing(const std::filesystem::path& path, std::vector<std::string>* notes) {
  std::string stem = path.string();
  const bool svg = path.extension() == ".svg";
  const std::filesystem::path parts =
      svg ? std::filesystem::path(stem.substr(0, stem.size() - 4) + "_parts.json") : path;
  const std::string suffix = "_parts.json";
  const std::filesystem::path svg_path =
      svg ? path
      : stem.size() > suffix.size() && stem.ends_with(suffix)
          ? std::filesystem::path(stem.substr(0, stem.size() - suffix.size()) + ".svg")
          : std::filesystem::path();
  if (svg && !std::filesystem::exists(parts)) {
    throw InputError(path.string() + ": a FreeSewing SVG is read with its parts file, " +
                     parts.string() + ", which is not there");
  }
  const std::string svg_text =
      !svg_path.empty() && std::filesystem::exists(svg_path) ? read_file(svg_path.string()) : "";
  if (svg_text.empty() && notes) {
    notes->push_back(parts.string() + ": no SVG beside it, so no notches, grain or fold lines");
  }
  return import_freesewing(read_file(parts.string()), svg_text, parts.string(), notes);
}

}  // namespace toile
