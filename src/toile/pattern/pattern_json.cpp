#include "toile/pattern/pattern_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <nlohmann/json.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/json_reader.hpp"

namespace toile {
namespace {

using nlohmann::ordered_json;

constexpr const char* kFormatName = "toile-pattern";

using Range = JsonValue::Range;
constexpr Range kLengthCm{-1e5, 1e5};  ///< points, offsets, translations: ±1 km
constexpr Range kAngleDeg{-3600, 3600};
constexpr Range kRadiusCm{0, 1e5};

// ---- reading ---------------------------------------------------------------

constexpr const char* kPoint = "a point [x, y]";
constexpr const char* kVector = "a vector [x, y, z]";
constexpr const char* kVertexIndex = "a vertex index (a whole number from 0)";

PieceSide read_side(const JsonValue& v) {
  v.expect(v.j().is_string() && (v.j() == "front" || v.j() == "back"), "\"front\" or \"back\"");
  return v.j() == "back" ? PieceSide::kBack : PieceSide::kFront;
}

NamedEdge read_edge(const JsonValue& v, std::size_t outline_size) {
  v.object({"name", "from", "to"});
  const auto vertex = [&](const char* key, const char* what) {
    const JsonValue idx = v.get(key, what);
    const int i = idx.index(kVertexIndex);
    if (static_cast<std::size_t>(i) >= outline_size) {
      idx.fail("vertex " + std::to_string(i) + " is beyond the outline's " +
               std::to_string(outline_size) + " points");
    }
    return i;
  };
  NamedEdge e;
  e.name = v.get("name", "the edge's name (a string)").string();
  e.span.from = vertex("from", "the outline vertex where the edge starts");
  e.span.to = vertex("to", "the outline vertex where the edge ends");
  return e;
}

Arrangement read_arrangement(const JsonValue& v) {
  v.object({"landmark", "side", "offset_cm", "wrap_radius_cm"});
  Arrangement a;
  a.landmark = v.get("landmark", "the body landmark the piece starts next to (a string)").string();
  if (const auto s = v.find("side")) a.side = read_side(*s);
  if (const auto o = v.find("offset_cm")) a.offset_cm = o->vec3(kVector, kLengthCm);
  if (const auto r = v.find("wrap_radius_cm")) a.wrap_radius_cm = r->number(kRadiusCm);
  return a;
}

constexpr const char* kNotchKinds[] = {"slit", "t", "castle", "check", "u"};

Notch read_notch(const JsonValue& v) {
  v.object({"at_cm", "angle_deg", "kind", "depth_cm", "width_cm"});
  Notch n;
  n.at_cm = v.get("at_cm", "the notch's point [x, y] (cm)").vec2(kPoint, kLengthCm);
  if (const auto a = v.find("angle_deg")) n.angle_deg = a->number(kAngleDeg);
  if (const auto k = v.find("kind")) {
    const auto* kind = std::find(std::begin(kNotchKinds), std::end(kNotchKinds), k->string());
    k->expect(kind != std::end(kNotchKinds), "\"slit\", \"t\", \"castle\", \"check\" or \"u\"");
    n.kind = static_cast<NotchKind>(kind - std::begin(kNotchKinds));
  }
  if (const auto d = v.find("depth_cm")) n.depth_cm = d->number(kRadiusCm);
  if (const auto w = v.find("width_cm")) n.width_cm = w->number(kRadiusCm);
  return n;
}

std::vector<Vec2> read_points(const JsonValue& v, const std::string& what) {
  std::vector<Vec2> points;
  for (const JsonValue& pt : v.elements(what)) points.push_back(pt.vec2(kPoint, kLengthCm));
  return points;
}

// What a pattern maker's file carries besides the outline (version 2).
void read_marks(const JsonValue& v, Piece& p) {
  if (const auto n = v.find("notches")) {
    for (const JsonValue& e : n->elements("an array of notches {at_cm, …}")) {
      p.notches.push_back(read_notch(e));
    }
  }
  if (const auto lines = v.find("internal_lines")) {
    for (const JsonValue& l : lines->elements("an array of polylines")) {
      p.internal_lines.push_back(read_points(l, "a polyline: an array of [x, y] points (cm)"));
    }
  }
  if (const auto d = v.find("drill_holes")) {
    p.drill_holes = read_points(*d, "an array of [x, y] points (cm)");
  }
  if (const auto c = v.find("cut_outline")) {
    p.cut_outline = read_points(*c, "the cut line: an array of [x, y] points (cm)");
  }
  if (const auto q = v.find("quantity")) p.quantity = q->index("the pieces cut, a whole number");
  if (const auto q = v.find("quantity_mirrored")) {
    p.quantity_mirrored = q->index("the pieces cut face down, a whole number");
  }
  if (const auto m = v.find("material")) p.material = m->string();
}

Piece read_piece(const JsonValue& v) {
  v.object({"name", "side", "grain_deg", "outline", "edges", "arrangement", "translation_cm",
            "rotation_deg", "notches", "internal_lines", "drill_holes", "cut_outline", "quantity",
            "quantity_mirrored", "material"});
  Piece p;
  p.name = v.get("name", "the piece's name (a string)").string();
  if (const auto s = v.find("side")) p.side = read_side(*s);
  if (const auto g = v.find("grain_deg")) p.grain_deg = g->number(kAngleDeg);
  const std::string points = "an array of [x, y] points (cm), counter-clockwise";
  for (const JsonValue& pt : v.get("outline", "the outline: " + points).elements(points)) {
    p.outline.push_back(pt.vec2(kPoint, kLengthCm));
  }
  if (const auto edges = v.find("edges")) {
    for (const JsonValue& e : edges->elements("an array of edges {name, from, to}")) {
      p.edges.push_back(read_edge(e, p.outline.size()));
    }
  }
  if (const auto a = v.find("arrangement")) p.arrangement = read_arrangement(*a);
  if (const auto t = v.find("translation_cm")) p.translation_cm = t->vec3(kVector, kLengthCm);
  if (const auto r = v.find("rotation_deg")) p.rotation_deg = r->vec3(kVector, kAngleDeg);
  read_marks(v, p);
  return p;
}

SeamSide read_seam_side(const JsonValue& v) {
  v.object({"piece", "from", "to"});
  return {v.get("piece", "the name of a piece (a string)").string(),
          {v.get("from", "the outline vertex where this side starts").index(kVertexIndex),
           v.get("to", "the outline vertex where this side ends").index(kVertexIndex)}};
}

Seam read_seam(const JsonValue& v) {
  v.object({"name", "a", "b", "same_direction"});
  Seam s;
  if (const auto n = v.find("name")) s.name = n->string();
  s.a = read_seam_side(v.get("a", "side a: {piece, from, to}"));
  s.b = read_seam_side(v.get("b", "side b: {piece, from, to}"));
  if (const auto d = v.find("same_direction")) s.same_direction = d->boolean();
  return s;
}

ConstraintPoint read_constraint(const JsonValue& v) {
  v.object({"piece", "point_cm", "landmark"});
  return {v.get("piece", "the name of a piece (a string)").string(),
          v.get("point_cm", "the point on the piece [x, y] (cm)").vec2(kPoint, kLengthCm),
          v.get("landmark", "the body landmark that holds the point (a string)").string()};
}

Garment read_garment(const JsonValue& v) {
  v.object({"name", "size", "fabric", "placed_for", "pieces", "seams", "constraints"});
  Garment g;
  g.name = v.get("name", "the garment's name (a string)").string();
  if (const auto s = v.find("size")) g.size = s->string();
  if (const auto f = v.find("fabric")) g.fabric = f->string();
  if (const auto b = v.find("placed_for")) g.placed_for = b->string();
  for (const JsonValue& p : v.get("pieces", "an array of pieces").elements("an array of pieces")) {
    g.pieces.push_back(read_piece(p));
  }
  if (const auto seams = v.find("seams")) {
    for (const JsonValue& s : seams->elements("an array of seams")) g.seams.push_back(read_seam(s));
  }
  if (const auto cs = v.find("constraints")) {
    for (const JsonValue& c : cs->elements("an array of constraint points")) {
      g.constraints.push_back(read_constraint(c));
    }
  }
  return g;
}

// ---- writing ---------------------------------------------------------------

ordered_json to_json(const Vec2& v) {
  return ordered_json::array({v.x(), v.y()});
}
ordered_json to_json(const Vec3& v) {
  return ordered_json::array({v.x(), v.y(), v.z()});
}
const char* to_json(PieceSide side) {
  return side == PieceSide::kBack ? "back" : "front";
}

ordered_json to_json(const std::vector<Vec2>& points) {
  ordered_json j = ordered_json::array();
  for (const Vec2& v : points) j.push_back(to_json(v));
  return j;
}

// Written only where a piece has them, so patterns without stay as they were.
void write_marks(const Piece& p, ordered_json& j) {
  if (!p.notches.empty()) {
    j["notches"] = ordered_json::array();
    for (const Notch& n : p.notches) {
      ordered_json notch = {{"at_cm", to_json(n.at_cm)},
                            {"angle_deg", n.angle_deg},
                            {"kind", kNotchKinds[static_cast<int>(n.kind)]}};
      if (n.depth_cm != 0) notch["depth_cm"] = n.depth_cm;
      if (n.width_cm != 0) notch["width_cm"] = n.width_cm;
      j["notches"].push_back(notch);
    }
  }
  if (!p.internal_lines.empty()) {
    j["internal_lines"] = ordered_json::array();
    for (const auto& line : p.internal_lines) j["internal_lines"].push_back(to_json(line));
  }
  if (!p.drill_holes.empty()) j["drill_holes"] = to_json(p.drill_holes);
  if (!p.cut_outline.empty()) j["cut_outline"] = to_json(p.cut_outline);
  if (p.quantity != 1) j["quantity"] = p.quantity;
  if (p.quantity_mirrored != 0) j["quantity_mirrored"] = p.quantity_mirrored;
  if (!p.material.empty()) j["material"] = p.material;
}

ordered_json to_json(const Piece& p) {
  ordered_json j;
  j["name"] = p.name;
  j["side"] = to_json(p.side);
  j["grain_deg"] = p.grain_deg;
  j["outline"] = ordered_json::array();
  for (const Vec2& v : p.outline) j["outline"].push_back(to_json(v));
  j["edges"] = ordered_json::array();
  for (const NamedEdge& e : p.edges) {
    j["edges"].push_back({{"name", e.name}, {"from", e.span.from}, {"to", e.span.to}});
  }
  if (p.arrangement) {
    const Arrangement& a = *p.arrangement;
    j["arrangement"] = {{"landmark", a.landmark},
                        {"side", to_json(a.side)},
                        {"offset_cm", to_json(a.offset_cm)},
                        {"wrap_radius_cm", a.wrap_radius_cm}};
  }
  if (p.translation_cm) j["translation_cm"] = to_json(*p.translation_cm);
  if (p.rotation_deg) j["rotation_deg"] = to_json(*p.rotation_deg);
  write_marks(p, j);
  return j;
}

ordered_json to_json(const SeamSide& s) {
  return {{"piece", s.piece}, {"from", s.span.from}, {"to", s.span.to}};
}

ordered_json to_json(const Garment& g) {
  ordered_json j;
  j["name"] = g.name;
  if (!g.size.empty()) j["size"] = g.size;
  j["fabric"] = g.fabric;
  if (!g.placed_for.empty()) j["placed_for"] = g.placed_for;
  j["pieces"] = ordered_json::array();
  for (const Piece& p : g.pieces) j["pieces"].push_back(to_json(p));
  j["seams"] = ordered_json::array();
  for (const Seam& s : g.seams) {
    j["seams"].push_back({{"name", s.name},
                          {"a", to_json(s.a)},
                          {"b", to_json(s.b)},
                          {"same_direction", s.same_direction}});
  }
  j["constraints"] = ordered_json::array();
  for (const ConstraintPoint& c : g.constraints) {
    j["constraints"].push_back(
        {{"piece", c.piece}, {"point_cm", to_json(c.point_cm)}, {"landmark", c.landmark}});
  }
  return j;
}

// Pretty-prints with arrays of plain values (points, vectors) on one line.
// Numbers are nlohmann's shortest round-trip form, so reading them back
// gives the same doubles bit for bit.
void print(std::string& out, const ordered_json& j, int indent, const std::string& ptr) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    throw OutputError("cannot write the pattern: " + ptr + " is " +
                      std::to_string(j.get<double>()) + ", which JSON cannot hold");
  }
  if (j.is_string()) {
    try {
      out += j.dump();
    } catch (const ordered_json::type_error&) {
      throw OutputError("cannot write the pattern: the text at " + ptr + " is not valid UTF-8");
    }
    return;
  }
  if (!j.is_structured()) {
    out += j.dump();
    return;
  }
  if (j.empty()) {
    out += j.is_array() ? "[]" : "{}";
    return;
  }
  const bool flat = j.is_array() && std::none_of(j.begin(), j.end(), [](const ordered_json& e) {
                      return e.is_structured();
                    });
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  out += j.is_array() ? '[' : '{';
  std::size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += i == 0 ? "" : ",";
    if (!flat) out += "\n" + pad;
    if (flat && i > 0) out += ' ';
    if (j.is_object()) {
      out += ordered_json(it.key()).dump() + ": ";
      print(out, *it, indent + 2, json_child_pointer(ptr, it.key()));
    } else {
      print(out, *it, indent + 2, ptr + "/" + std::to_string(i));
    }
  }
  if (!flat) out += "\n" + std::string(static_cast<std::size_t>(indent), ' ');
  out += j.is_array() ? ']' : '}';
}

}  // namespace

Pattern parse_pattern_json(std::string_view text, const std::string& name) {
  const ordered_json doc = parse_json_text(text, name);
  const JsonValue root(name, doc, "");
  root.expect(doc.is_object(), "a toile-pattern object {\"format\": \"toile-pattern\", …}");
  if (!doc.contains("format") && doc.contains("pattern")) {
    root.fail("this looks like a GarmentCode pattern; import it as one (load_garmentcode)");
  }
  root.object({"format", "version", "units", "garments"});
  const JsonValue format = root.get("format", "\"toile-pattern\"");
  format.expect(format.j() == kFormatName, "\"toile-pattern\"");
  const JsonValue version = root.get("version", "the format version (1)");
  version.expect(version.j().is_number_integer(), "the format version, a whole number");
  const auto v = version.j().get<std::int64_t>();
  if (v < 1 || v > kPatternJsonVersion) {
    version.fail("unsupported toile-pattern version " + std::to_string(v) +
                 " (this Toile reads version " + std::to_string(kPatternJsonVersion) + ")");
  }
  if (const auto units = root.find("units")) {
    units->expect(units->j() == "cm", "\"cm\" (the only unit of this version)");
  }
  Pattern pattern;
  const JsonValue garments = root.get("garments", "an array of garments");
  for (const JsonValue& g : garments.elements("an array of garments")) {
    pattern.garments.push_back(read_garment(g));
  }
  validate_garments(pattern.garments, name);  // gathers allowed: see the format's spec
  return pattern;
}

Pattern load_pattern_json(const std::filesystem::path& path) {
  return parse_pattern_json(read_file(path.string()), path.string());
}

std::string pattern_to_json(const Pattern& pattern) {
  ordered_json doc;
  doc["format"] = kFormatName;
  // Version 1 readers refuse keys they do not know: a pattern without sizes,
  // notches or the other marks is written as version 1.
  const bool marks = std::any_of(pattern.garments.begin(), pattern.garments.end(), [](auto& g) {
    return !g.size.empty() || std::any_of(g.pieces.begin(), g.pieces.end(), [](const Piece& p) {
      ordered_json j;
      write_marks(p, j);
      return !j.empty();
    });
  });
  doc["version"] = marks ? kPatternJsonVersion : 1;
  doc["units"] = "cm";
  doc["garments"] = ordered_json::array();
  for (const Garment& g : pattern.garments) doc["garments"].push_back(to_json(g));
  std::string out;
  print(out, doc, 0, "");
  out += '\n';
  return out;
}

void save_pattern_json(const Pattern& pattern, const std::filesystem::path& path) {
  write_file_atomically(path, pattern_to_json(pattern));
}

}  // namespace toile
