#include "toile/pattern/garmentcode.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/json_reader.hpp"
#include "toile/pattern/piece_role.hpp"

namespace toile {
namespace {

// Ordered, so that pieces come in the file's panel order.
using json = nlohmann::ordered_json;

constexpr double kMaxCoordinateCm = 1e5;  // ±1 km: anything beyond is a unit mistake
// A placed garment's top above this is in a frame with the feet at y = 0.
constexpr double kFeetFrameTopCm = 75.0;

struct Units {
  double cm_per_unit = 1.0;        // 100 / units_in_meter
  bool absolute_controls = false;  // curvature_coords "absolute"
};

Units read_units(const JsonValue& root) {
  Units u;
  const auto props = root.find("properties");
  if (!props) return u;
  props->expect(props->j().is_object(), "an object of properties");
  if (const auto m = props->find("units_in_meter")) {
    const double units_in_meter = m->number();
    if (!(units_in_meter > 0)) m->fail("expected a positive number of units in a metre");
    u.cm_per_unit = 100.0 / units_in_meter;
  }
  if (const auto c = props->find("curvature_coords")) {
    c->expect(c->j() == "relative" || c->j() == "absolute", "\"relative\" or \"absolute\"");
    u.absolute_controls = c->j() == "absolute";
  }
  return u;
}

// A Bézier control point: relative to the edge (P = start + u·(end − start)
// + v·perp(end − start), perp(dx, dy) = (−dy, dx)) or absolute, in file units.
Vec2 control_point(const JsonValue& v, const Vec2& p0, const Vec2& p1, const Units& units) {
  const Vec2 uv = v.vec2("a control point [u, v]");
  const Vec2 d = p1 - p0;
  const Vec2 p = units.absolute_controls ? Vec2(units.cm_per_unit * uv)
                                         : Vec2(p0 + uv.x() * d + uv.y() * Vec2(-d.y(), d.x()));
  if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinateCm) {
    v.fail("the control point lies beyond ±1 km");
  }
  return p;
}

// The points of an edge from p0 to p1 (cm), after p0, p1 included.
std::vector<Vec2> edge_points(const Vec2& p0, const Vec2& p1,
                              const std::optional<JsonValue>& curvature, const Units& units) {
  if (!curvature) return {p1};
  // The older format: one relative quadratic control point [u, v].
  if (curvature->j().is_array()) {
    return flatten_quadratic(p0, control_point(*curvature, p0, p1, units), p1, kCurveToleranceCm);
  }
  curvature->expect(curvature->j().is_object(),
                    "a curvature {\"type\": …, \"params\": […]} or a control point [u, v]");
  const JsonValue type = curvature->get("type", "\"quadratic\", \"cubic\" or \"circle\"");
  const JsonValue params = curvature->get("params", "the curve's parameters (an array)");
  if (type.j() == "quadratic") {
    params.expect(params.j().is_array() && params.j().size() == 1, "[[u, v]]");
    return flatten_quadratic(p0, control_point(params.at(0), p0, p1, units), p1, kCurveToleranceCm);
  }
  if (type.j() == "cubic") {
    params.expect(params.j().is_array() && params.j().size() == 2, "[[u1, v1], [u2, v2]]");
    return flatten_cubic(p0, control_point(params.at(0), p0, p1, units),
                         control_point(params.at(1), p0, p1, units), p1, kCurveToleranceCm);
  }
  if (type.j() == "circle") {
    params.expect(params.j().is_array() && params.j().size() == 3, "[radius, large_arc, right]");
    const double radius = params.at(0).number() * units.cm_per_unit;
    if (!(radius > 0 && radius <= kMaxCoordinateCm)) {
      params.at(0).fail("expected a positive radius up to 1 km");
    }
    // `right`: the arc bulges to the right of the edge's direction (its
    // midpoint's relative v < 0 in GarmentCode's CircleEdge), which with
    // y up is SVG's sweep flag: counter-clockwise about the centre.
    return flatten_arc(p0, p1, radius, params.at(1).flag(), params.at(2).flag(), kCurveToleranceCm);
  }
  type.expect(false, "\"quadratic\", \"cubic\" or \"circle\"");
  return {};
}

struct ImportedPanel {
  Piece piece;
  std::vector<OutlineSpan> spans;  ///< per GarmentCode edge, in the piece's outline
  bool reversed = false;           ///< the panel was clockwise
};

ImportedPanel read_panel(const JsonValue& v, const std::string& panel_name, const Units& units) {
  v.expect(v.j().is_object(), "a panel {\"vertices\": …, \"edges\": …}");
  ImportedPanel out;
  Piece& piece = out.piece;
  piece.name = panel_name;
  piece.side = piece_role(panel_name).side;

  const JsonValue vs = v.get("vertices", "the panel's corners, an array of [x, y]");
  vs.expect(vs.j().is_array() && vs.j().size() >= 2, "an array of at least two [x, y]");
  std::vector<Vec2> vertices;
  for (std::size_t i = 0; i < vs.j().size(); ++i) {
    const JsonValue vertex = vs.at(i);
    vertices.push_back(units.cm_per_unit * vertex.vec2("a vertex [x, y]"));
    if (vertices.back().cwiseAbs().maxCoeff() > kMaxCoordinateCm) {
      vertex.fail("the vertex lies beyond ±1 km (wrong units_in_meter?)");
    }
  }

  const JsonValue es = v.get("edges", "the panel's edges, an array of {\"endpoints\": [i, j]}");
  es.expect(es.j().is_array() && !es.j().empty(), "a non-empty array of edges");
  const std::size_t n = es.j().size();
  std::vector<int> starts(n), ends(n);
  for (std::size_t k = 0; k < n; ++k) {
    const JsonValue e = es.at(k);
    e.expect(e.j().is_object(), "an edge {\"endpoints\": [i, j], …}");
    const JsonValue ep = e.get("endpoints", "[start vertex, end vertex]");
    ep.expect(ep.j().is_array() && ep.j().size() == 2, "[start vertex, end vertex]");
    starts[k] = ep.at(0).index(vertices.size(), "vertices");
    ends[k] = ep.at(1).index(vertices.size(), "vertices");
    if (vertices[static_cast<std::size_t>(starts[k])] ==
        vertices[static_cast<std::size_t>(ends[k])]) {
      ep.fail("the edge starts and ends at the same place");
    }
  }
  // The edges must chain into one loop, in order, visiting each vertex once.
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    if (ends[k] != starts[next]) {
      es.at(next)
          .get("endpoints", "")
          .at(0)
          .fail("the edge starts at vertex " + std::to_string(starts[next]) +
                " but the edge before it ends at vertex " + std::to_string(ends[k]) +
                "; a panel's edges must form a loop, in order");
    }
    if (std::count(starts.begin(), starts.end(), starts[k]) > 1) {
      es.at(k).fail("vertex " + std::to_string(starts[k]) +
                    " starts two edges; a panel's edges must form one simple loop");
    }
  }

  // Walk the loop, flattening curves; edge k spans from its start vertex to
  // the next edge's.
  std::vector<int> first(n);
  for (std::size_t k = 0; k < n; ++k) {
    first[k] = static_cast<int>(piece.outline.size());
    const Vec2& p0 = vertices[static_cast<std::size_t>(starts[k])];
    const Vec2& p1 = vertices[static_cast<std::size_t>(ends[k])];
    piece.outline.push_back(p0);
    const std::vector<Vec2> pts = edge_points(p0, p1, es.at(k).find("curvature"), units);
    piece.outline.insert(piece.outline.end(), pts.begin(), pts.end() - 1);
  }
  for (std::size_t k = 0; k < n; ++k) out.spans.push_back({first[k], first[(k + 1) % n]});

  // A clockwise panel faces the other way: reverse its outline (keeping
  // vertex 0 first), so that old vertex i becomes (m − i) mod m, and each
  // span runs from its old end to its old start.
  if (outline_area(piece.outline) < 0) {
    out.reversed = true;
    const int m = static_cast<int>(piece.outline.size());
    std::reverse(piece.outline.begin() + 1, piece.outline.end());
    const auto moved = [m](int i) { return (m - i) % m; };
    for (OutlineSpan& s : out.spans) s = {moved(s.to), moved(s.from)};
  }
  for (std::size_t k = 0; k < n; ++k)
    piece.edges.push_back({"e" + std::to_string(k), out.spans[k]});

  if (const auto t = v.find("translation")) {
    piece.translation_cm = units.cm_per_unit * t->vec3("a translation [x, y, z]");
  }
  if (const auto r = v.find("rotation")) {
    piece.rotation_deg = r->vec3("a rotation [rx, ry, rz] (XYZ Euler angles, degrees)");
  }
  return out;
}

// The garment's name: the file's stem without "_specification"; for
// GarmentCode's standard file names, the folder's name.
std::string name_from_path(const std::string& name) {
  const std::filesystem::path path(name);
  std::string stem = path.stem().string();
  const std::string suffix = "_specification";
  if (stem.size() > suffix.size() && stem.ends_with(suffix))
    stem.resize(stem.size() - suffix.size());
  if ((stem == "specification" || stem == "template" || stem == "prediction") &&
      !path.parent_path().filename().empty()) {
    return path.parent_path().filename().string();
  }
  return stem;
}

// The body the panels' 3D placement was made for. GarmentCode places on
// bodies standing with their feet at y = 0, so a garment's top (a waist, a
// neckline) is a metre or more up; Garment-Pattern-Generator places on the
// SMPL template with its pelvis at the origin, so the same top is within
// 60 cm of it. Nothing when a panel has no placement.
std::string placed_for(const std::vector<Piece>& pieces) {
  double top = -std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces) {
    if (!piece.translation_cm) return {};
    for (const Vec2& v : piece.outline) top = std::max(top, own_position_cm(piece, v)->y());
  }
  return top > kFeetFrameTopCm ? "garmentcode" : "garment_pattern_generator";
}

}  // namespace

Pattern import_garmentcode(std::string_view text, const std::string& name) {
  const json doc = parse_json_text(text, name);
  const JsonValue root(name, doc, "");
  root.expect(doc.is_object(), "a GarmentCode specification {\"pattern\": {\"panels\": …}}");
  const Units units = read_units(root);
  const JsonValue pattern = root.get("pattern", "the pattern: {\"panels\": …, \"stitches\": …}");
  const JsonValue panels = pattern.get("panels", "the panels: an object of named panels");
  panels.expect(panels.j().is_object() && !panels.j().empty(), "a non-empty object of panels");

  Garment garment;
  garment.name = name_from_path(name);
  if (const auto n = pattern.find("name")) {
    n->expect(n->j().is_string(), "the pattern's name (a string)");
    garment.name = n->j().get<std::string>();
  }

  std::vector<ImportedPanel> imported;
  std::map<std::string, std::size_t> by_name;
  for (const auto& item : panels.j().items()) {
    by_name[item.key()] = imported.size();
    imported.push_back(read_panel(panels.get(item.key(), "a panel"), item.key(), units));
  }
  for (const ImportedPanel& p : imported) garment.pieces.push_back(p.piece);
  garment.placed_for = placed_for(garment.pieces);

  if (const auto stitches = pattern.find("stitches")) {
    stitches->expect(stitches->j().is_array(), "an array of stitches");
    for (std::size_t k = 0; k < stitches->j().size(); ++k) {
      const JsonValue st = stitches->at(k);
      st.expect(st.j().is_array(),
                "a stitch [{\"panel\": …, \"edge\": …}, {\"panel\": …, \"edge\": …}]");
      std::vector<std::pair<const ImportedPanel*, int>> sides;
      bool right_wrong = false;
      for (std::size_t i = 0; i < st.j().size(); ++i) {
        const JsonValue item = st.at(i);
        if (item.j().is_string()) {
          item.expect(item.j() == "right_wrong", "the flag \"right_wrong\"");
          right_wrong = true;
          continue;
        }
        item.expect(item.j().is_object(), "an edge {\"panel\": …, \"edge\": …}");
        const JsonValue panel = item.get("panel", "the name of a panel");
        panel.expect(panel.j().is_string(), "the name of a panel (a string)");
        const auto found = by_name.find(panel.j().get<std::string>());
        if (found == by_name.end()) {
          panel.fail("no panel is named " + panel.j().dump());
        }
        const ImportedPanel& p = imported[found->second];
        sides.emplace_back(&p, item.get("edge", "the index of one of the panel's edges")
                                   .index(p.spans.size(), "edges of panel '" + p.piece.name + "'"));
      }
      if (sides.size() != 2) {
        st.fail("expected a stitch of exactly two edges (got " + std::to_string(sides.size()) +
                "); only 1-to-1 stitches are supported");
      }
      const auto& [pa, ea] = sides[0];
      const auto& [pb, eb] = sides[1];
      Seam seam;
      seam.name = pa->piece.name + ".e" + std::to_string(ea) + "-" + pb->piece.name + ".e" +
                  std::to_string(eb);
      seam.a = {pa->piece.name, pa->spans[static_cast<std::size_t>(ea)]};
      seam.b = {pb->piece.name, pb->spans[static_cast<std::size_t>(eb)]};
      // GarmentCode sews a's start to b's end unless "right_wrong"; each
      // reversed panel turns its edge around.
      seam.same_direction = (right_wrong != pa->reversed) != pb->reversed;
      garment.seams.push_back(std::move(seam));
    }
  }

  try {
    // Seam lengths are not compared: GarmentCode gathers a longer edge onto
    // a shorter one on purpose (dress_pencil's bodice onto its skirt).
    validate_garment(garment, std::numeric_limits<double>::infinity());
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
  return {{std::move(garment)}};
}

Pattern load_garmentcode(const std::filesystem::path& path) {
  return import_garmentcode(read_file(path.string()), path.string());
}

bool looks_like_garmentcode(std::string_view text) {
  const json doc = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object()) return false;
  const auto pattern = doc.find("pattern");
  return pattern != doc.end() && pattern->is_object() && pattern->contains("panels") &&
         pattern->at("panels").is_object();
}

}  // namespace toile
