#include "toile/pattern/cloth_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <map>
#include <set>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/cloth_nodes.hpp"

namespace toile {
namespace {

// ---- reading -----------------------------------------------------------------

struct Line {
  int number;
  std::vector<std::string> tokens;
};

bool is_integer(const std::string& t) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && ptr == t.data() + t.size();
}

class Reader {
 public:
  Reader(std::string_view text, std::string name) : name_(std::move(name)) {
    int number = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      ++number;
      std::string_view line = text.substr(pos, end - pos);
      if (const auto hash = line.find('#'); hash != std::string_view::npos) {
        line = line.substr(0, hash);
      }
      Line l{number, {}};
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) l.tokens.emplace_back(line.substr(start, i - start));
      }
      if (!l.tokens.empty()) lines_.push_back(std::move(l));
      if (end == text.size()) break;
      pos = end + 1;
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }
  const Line* peek() const { return at_ < lines_.size() ? &lines_[at_] : nullptr; }
  bool has_keyword(const char* keyword) const {
    const Line* l = peek();
    return l && l->tokens[0] == keyword;
  }
  // The next line, without its keyword when it starts with it; `fields`
  // tokens must remain.
  std::vector<std::string> next(const char* keyword, std::size_t fields, const std::string& what,
                                bool keyword_required = false) {
    if (at_ >= lines_.size()) {
      throw InputError(name_ + ":" + std::to_string(last_line() + 1) + ": expected " + what +
                       ", found the end of the file");
    }
    const Line& l = lines_[at_++];
    line_ = l.number;
    std::vector<std::string> t = l.tokens;
    if (keyword && !t.empty() && t[0] == keyword) {
      t.erase(t.begin());
    } else if (keyword_required) {
      fail(l.number, "expected " + what);
    }
    if (t.size() != fields) {
      fail(l.number, "expected " + what + " (" + std::to_string(fields) + " fields), found " +
                         std::to_string(t.size()));
    }
    return t;
  }
  int integer(const std::string& t, const char* what, int lo, int hi) const {
    int v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || v < lo || v > hi) {
      fail(line_, "expected " + std::string(what) + " (an integer in [" + std::to_string(lo) +
                      ", " + std::to_string(hi) + "]), found '" + t + "'");
    }
    return v;
  }
  double real(const std::string& t, const char* what) const {
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v) || std::abs(v) > 1e6) {
      fail(line_, "expected " + std::string(what) + " (a finite number), found '" + t + "'");
    }
    return v;
  }
  int line() const { return line_; }

 private:
  int last_line() const { return lines_.empty() ? 0 : lines_.back().number; }
  std::string name_;
  std::vector<Line> lines_;
  std::size_t at_ = 0;
  int line_ = 0;
};

constexpr int kMaxCount = 10'000'000;
constexpr int kMaxSide = 100'000;

ClothPiece read_piece(Reader& rd) {
  ClothPiece p;
  auto h = rd.next("piece", 3, "a piece header: [piece] NAME WIDTH HEIGHT");
  p.name = h[0];
  if (is_integer(p.name)) rd.fail(rd.line(), "a piece name must not be a number: '" + p.name + "'");
  p.width = rd.integer(h[1], "the piece's width", 1, kMaxSide);
  p.height = rd.integer(h[2], "the piece's height", 1, kMaxSide);
  if (static_cast<double>(p.width) * p.height > kMaxGridPoints) {
    rd.fail(rd.line(),
            "piece '" + p.name + "' is " + h[1] + " x " + h[2] + " grid points, more than the " +
                std::to_string(static_cast<long long>(kMaxGridPoints)) + " a piece may have");
  }
  const int spans = rd.integer(rd.next("points", 1, "the point count: [points] COUNT")[0],
                               "the point count", 0, kMaxCount);
  for (int k = 0; k < spans; ++k) {
    const auto t = rd.next(nullptr, 3, "a point record: Y X1 X2");
    ClothSpan s{rd.integer(t[0], "y", 0, p.height - 1), rd.integer(t[1], "x1", 0, p.width - 1),
                rd.integer(t[2], "x2", 0, p.width - 1)};
    if (s.x2 < s.x1) rd.fail(rd.line(), "x2 must not be less than x1");
    p.spans.push_back(s);
  }
  const int corrections =
      rd.integer(rd.next("corrections", 1, "the correction count: [corrections] COUNT")[0],
                 "the correction count", 0, kMaxCount);
  for (int k = 0; k < corrections; ++k) {
    const auto t = rd.next(nullptr, 5, "a correction record: Y X DX DY DZ");
    p.corrections.push_back({rd.integer(t[0], "y", 0, p.height - 1),
                             rd.integer(t[1], "x", 0, p.width - 1), rd.real(t[2], "dx"),
                             rd.real(t[3], "dy"), rd.real(t[4], "dz")});
  }
  return p;
}

// The spans of a piece by row, sorted, for membership tests in log time.
class NodeIndex {
 public:
  explicit NodeIndex(const ClothPiece& p) {
    for (const ClothSpan& s : p.spans) rows_[s.y].emplace_back(s.x1, s.x2);
    for (auto& [y, spans] : rows_) std::sort(spans.begin(), spans.end());
  }
  bool has(ClothPoint q) const {
    const auto row = rows_.find(q.y);
    if (row == rows_.end()) return false;
    const auto& spans = row->second;
    const auto it = std::upper_bound(spans.begin(), spans.end(), std::make_pair(q.x, INT_MAX));
    return it != spans.begin() && std::prev(it)->second >= q.x;
  }

 private:
  std::map<int, std::vector<std::pair<int, int>>> rows_;
};

const ClothPiece* find(const ClothGarment& g, const std::string& name) {
  for (const ClothPiece& p : g.pieces)
    if (p.name == name) return &p;
  return nullptr;
}

ClothGarment read_garment(Reader& rd) {
  ClothGarment g;
  if (rd.has_keyword("garment")) g.name = rd.next("garment", 1, "garment NAME", true)[0];
  const int pieces = rd.integer(rd.next("pieces", 1, "the piece count: [pieces] COUNT")[0],
                                "the piece count", 1, 100'000);
  std::set<std::string> names;
  for (int k = 0; k < pieces; ++k) {
    g.pieces.push_back(read_piece(rd));
    if (!names.insert(g.pieces.back().name).second) {
      rd.fail(rd.line(), "two pieces are named '" + g.pieces.back().name + "'");
    }
    const ClothPiece& p = g.pieces.back();
    const NodeIndex index(p);
    for (const ClothCorrection& c : p.corrections) {
      if (!index.has({c.y, c.x})) {
        rd.fail(rd.line(), "piece '" + p.name + "': correction of (" + std::to_string(c.y) + ", " +
                               std::to_string(c.x) + "), which no point record covers");
      }
    }
  }
  std::map<std::string, NodeIndex> indices;
  for (const ClothPiece& p : g.pieces) indices.emplace(p.name, NodeIndex(p));
  const auto has_node = [&](const ClothPiece& p, ClothPoint q) {
    return indices.at(p.name).has(q);
  };
  // Sewing records, then the optional sections, until the next garment.
  while (const Line* l = rd.peek()) {
    const auto& t = l->tokens;
    const bool sewing =
        t[0] == "sewing" || (t.size() == 3 && is_integer(t[0]) && !is_integer(t[1]));
    if (sewing) {
      const auto h = rd.next("sewing", 3, "a sewing header: [sewing] COUNT FIRST SECOND");
      ClothSewing s{h[1], h[2], {}};
      const ClothPiece* a = find(g, s.first);
      const ClothPiece* b = find(g, s.second);
      if (!a || !b) {
        rd.fail(rd.line(), "sewing between '" + s.first + "' and '" + s.second +
                               "': no piece of that name in this garment");
      }
      const int count = rd.integer(h[0], "the sewing count", 0, kMaxCount);
      for (int k = 0; k < count; ++k) {
        const auto r = rd.next(nullptr, 4, "a sewing record: Y1 X1 Y2 X2");
        const ClothPoint p{rd.integer(r[0], "y1", 0, kMaxSide),
                           rd.integer(r[1], "x1", 0, kMaxSide)};
        const ClothPoint q{rd.integer(r[2], "y2", 0, kMaxSide),
                           rd.integer(r[3], "x2", 0, kMaxSide)};
        if (!has_node(*a, p) || !has_node(*b, q)) {
          rd.fail(rd.line(), "sewing record names a grid point that its piece does not have");
        }
        s.pairs.emplace_back(p, q);
      }
      g.sewings.push_back(std::move(s));
    } else if (t[0] == "fabric") {
      g.fabric = rd.next("fabric", 1, "fabric NAME", true)[0];
    } else if (t[0] == "constraints") {
      const int count = rd.integer(rd.next("constraints", 1, "constraints COUNT", true)[0],
                                   "the constraint count", 0, kMaxCount);
      for (int k = 0; k < count; ++k) {
        const auto r = rd.next(nullptr, 4, "a constraint record: PIECE Y X LANDMARK");
        ClothConstraint c{
            r[0], {rd.integer(r[1], "y", 0, kMaxSide), rd.integer(r[2], "x", 0, kMaxSide)}, r[3]};
        const ClothPiece* p = find(g, c.piece);
        if (!p || !has_node(*p, c.point)) {
          rd.fail(rd.line(), "constraint point is not a grid point of a piece of this garment");
        }
        g.constraints.push_back(c);
      }
    } else if (t[0] == "arrangement") {
      const int count = rd.integer(rd.next("arrangement", 1, "arrangement COUNT", true)[0],
                                   "the arrangement count", 0, kMaxCount);
      for (int k = 0; k < count; ++k) {
        const auto r =
            rd.next(nullptr, 7, "an arrangement record: PIECE LANDMARK front|back DX DY DZ RADIUS");
        if (!find(g, r[0])) rd.fail(rd.line(), "arrangement of unknown piece '" + r[0] + "'");
        if (r[2] != "front" && r[2] != "back") {
          rd.fail(rd.line(), "expected front or back, found '" + r[2] + "'");
        }
        Arrangement a;
        a.landmark = r[1];
        a.side = r[2] == "front" ? PieceSide::kFront : PieceSide::kBack;
        a.offset_cm = {rd.real(r[3], "dx"), rd.real(r[4], "dy"), rd.real(r[5], "dz")};
        a.wrap_radius_cm = rd.real(r[6], "radius");
        g.arrangements.push_back({r[0], a});
      }
    } else {
      break;
    }
  }
  return g;
}

// ---- writing -----------------------------------------------------------------

template <typename T>
std::string num(T v) {
  std::array<char, 64> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ptr);
}

}  // namespace

ClothFile parse_cloth(std::string_view text, const std::string& name) {
  Reader rd(text, name);
  ClothFile f;
  if (rd.has_keyword("toile-cloth")) {
    const auto h = rd.next("toile-cloth", 1, "the header: toile-cloth VERSION", true);
    const int version = rd.integer(h[0], "the format version", 0, 1'000'000);
    if (version != kClothFormatVersion) {
      rd.fail(rd.line(), "unsupported .cloth version " + h[0] + " (this Toile reads version " +
                             std::to_string(kClothFormatVersion) + ")");
    }
  }
  const int garments = rd.integer(rd.next("garments", 1, "the garment count: [garments] COUNT")[0],
                                  "the garment count", 1, 100'000);
  const auto ws = rd.next("workspace", 2, "the workspace size: [workspace] WIDTH HEIGHT");
  f.workspace_width = rd.integer(ws[0], "the workspace width", 0, kMaxSide);
  f.workspace_height = rd.integer(ws[1], "the workspace height", 0, kMaxSide);
  if (rd.has_keyword("grid")) {
    f.grid_cm = rd.real(rd.next("grid", 1, "grid SPACING_CM", true)[0], "the grid spacing");
    if (!(f.grid_cm >= 0.1 && f.grid_cm <= 50)) {
      rd.fail(rd.line(), "the grid spacing must be in [0.1, 50] cm");
    }
  }
  for (int k = 0; k < garments; ++k) f.garments.push_back(read_garment(rd));
  if (const Line* l = rd.peek()) {
    rd.fail(l->number, "expected the end of the file after " + std::to_string(garments) +
                           " garment(s), found '" + l->tokens[0] + "'");
  }
  return f;
}

ClothFile load_cloth(const std::filesystem::path& path) {
  return parse_cloth(read_file(path.string()), path.string());
}

namespace {

// A name the reader can read back: one token, not an integer.
const std::string& token(const std::string& name, const char* what) {
  const bool bad =
      name.empty() || is_integer(name) || std::any_of(name.begin(), name.end(), [](char c) {
        return std::isspace(static_cast<unsigned char>(c)) || c == '#';
      });
  if (bad) {
    throw OutputError(std::string("cannot write .cloth: the ") + what + " name '" + name +
                      "' must be one token without spaces or '#', and not a number");
  }
  return name;
}

}  // namespace

std::string cloth_to_text(const ClothFile& f) {
  std::string out = "toile-cloth " + std::to_string(kClothFormatVersion) + "\n";
  out += "garments " + std::to_string(f.garments.size()) + "\n";
  out += "workspace " + std::to_string(f.workspace_width) + " " +
         std::to_string(f.workspace_height) + "\n";
  out += "grid " + num(f.grid_cm) + "\n";
  for (const ClothGarment& g : f.garments) {
    if (!g.name.empty()) out += "garment " + token(g.name, "garment") + "\n";
    out += "pieces " + std::to_string(g.pieces.size()) + "\n";
    for (const ClothPiece& p : g.pieces) {
      out += "piece " + token(p.name, "piece") + " " + std::to_string(p.width) + " " +
             std::to_string(p.height) + "\n";
      out += "points " + std::to_string(p.spans.size()) + "\n";
      for (const ClothSpan& s : p.spans) {
        out += std::to_string(s.y) + " " + std::to_string(s.x1) + " " + std::to_string(s.x2) + "\n";
      }
      out += "corrections " + std::to_string(p.corrections.size()) + "\n";
      for (const ClothCorrection& c : p.corrections) {
        out += std::to_string(c.y) + " " + std::to_string(c.x) + " " + num(c.dx) + " " + num(c.dy) +
               " " + num(c.dz) + "\n";
      }
    }
    for (const ClothSewing& s : g.sewings) {
      out += "sewing " + std::to_string(s.pairs.size()) + " " + s.first + " " + s.second + "\n";
      for (const auto& [a, b] : s.pairs) {
        out += std::to_string(a.y) + " " + std::to_string(a.x) + " " + std::to_string(b.y) + " " +
               std::to_string(b.x) + "\n";
      }
    }
    if (!g.fabric.empty()) out += "fabric " + token(g.fabric, "fabric") + "\n";
    if (!g.constraints.empty()) {
      out += "constraints " + std::to_string(g.constraints.size()) + "\n";
      for (const ClothConstraint& c : g.constraints) {
        out += c.piece + " " + std::to_string(c.point.y) + " " + std::to_string(c.point.x) + " " +
               token(c.landmark, "landmark") + "\n";
      }
    }
    if (!g.arrangements.empty()) {
      out += "arrangement " + std::to_string(g.arrangements.size()) + "\n";
      for (const ClothArrangement& a : g.arrangements) {
        const Arrangement& r = a.arrangement;
        out += a.piece + " " + token(r.landmark, "landmark") + " " +
               (r.side == PieceSide::kFront ? "front" : "back") + " " + num(r.offset_cm.x()) + " " +
               num(r.offset_cm.y()) + " " + num(r.offset_cm.z()) + " " + num(r.wrap_radius_cm) +
               "\n";
      }
    }
  }
  return out;
}

void save_cloth(const ClothFile& file, const std::filesystem::path& path) {
  write_file_atomically(path, cloth_to_text(file));
}

GridNodes cloth_piece_nodes(const ClothPiece& piece, double grid_cm) {
  GridNodes nodes;
  for (const ClothSpan& s : piece.spans)
    for (int x = s.x1; x <= s.x2; ++x) {
      nodes[{x, s.y}] = GridNode{Vec2(x * grid_cm, s.y * grid_cm), 0.0, -1.0, false};
    }
  for (const ClothCorrection& c : piece.corrections) {
    GridNode& n = nodes[{c.x, c.y}];
    n.position += Vec2(c.dx, c.dy);
    n.dz_cm = c.dz;
  }
  return nodes;
}

namespace {

// A piece's stored nodes as .cloth spans and corrections.
ClothPiece stored_piece(const std::string& name, const GridNodes& nodes, double h) {
  ClothPiece p;
  p.name = name;
  std::vector<std::pair<std::array<int, 2>, Vec2>> by_row;  // (y, x), offset
  for (const auto& [key, node] : nodes) {
    p.width = std::max(p.width, key.first + 1);
    p.height = std::max(p.height, key.second + 1);
    by_row.push_back(
        {{key.second, key.first}, node.position - Vec2(key.first * h, key.second * h)});
  }
  std::sort(by_row.begin(), by_row.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [yx, d] : by_row) {
    const auto [y, x] = yx;
    if (!p.spans.empty() && p.spans.back().y == y && p.spans.back().x2 == x - 1) {
      p.spans.back().x2 = x;
    } else {
      p.spans.push_back({y, x, x});
    }
    if (d.squaredNorm() > 0) p.corrections.push_back({y, x, d.x(), d.y(), 0.0});
  }
  return p;
}

}  // namespace

ClothGarment garment_to_cloth(const Garment& garment, double h) {
  // A .cloth piece is its grid points only, and its mesh is rebuilt from
  // them without the outline: a dart's wedge would be filled and its legs
  // left inside the mesh, with no boundary for its seam to sew.
  for (const Seam& seam : garment.seams) {
    if (const Piece* piece = garment.find_piece(seam.a.piece); piece && dart_of(*piece, seam)) {
      throw InputError("garment '" + garment.name + "': seam '" + seam.name +
                       "' is a dart, which the .cloth format cannot hold (its mesh is rebuilt "
                       "from grid points without the outline); save the pattern as JSON");
    }
  }
  ClothGarment out;
  out.name = garment.name;
  out.fabric = garment.fabric;
  std::map<std::string, PieceMesh> meshes;  // in the stored frame, for the seams
  std::map<std::string, Vec2> shift;        // the piece's frame less the stored one (cm)
  for (const Piece& piece : garment.pieces) {
    const PieceMesh first = discretize_piece(piece, h);
    if (first.positions.empty()) {
      throw InputError("garment '" + garment.name + "', piece '" + piece.name +
                       "': no particles at a " + std::to_string(h) +
                       " cm grid (the piece is smaller than the grid)");
    }
    const SettledNodes settled = settle_cloth_nodes(nodes_of_mesh(first), h);
    const Vec2 offset(settled.origin[0] * h, settled.origin[1] * h);
    PieceMesh mesh = settled.mesh;
    // Its boundary particles' places along the piece's own outline, where
    // the seams' spans are.
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
      if (mesh.outline_param[k] >= 0) {
        mesh.outline_param[k] = outline_param_at(piece.outline, mesh.positions[k] + offset);
      }
    }
    out.pieces.push_back(stored_piece(piece.name, settled.nodes, h));
    shift[piece.name] = offset;
    meshes.emplace(piece.name, std::move(mesh));
  }
  auto point_of = [&](const std::string& piece, int particle) {
    const auto& g = meshes.at(piece).grid[static_cast<std::size_t>(particle)];
    return ClothPoint{g[1], g[0]};
  };
  for (const Seam& seam : garment.seams) {
    const Piece& a = *garment.find_piece(seam.a.piece);
    const Piece& b = *garment.find_piece(seam.b.piece);
    const PieceMesh& ma = meshes.at(a.name);
    const PieceMesh& mb = meshes.at(b.name);
    ClothSewing s{a.name, b.name, {}};
    for (const auto& [pa, pb] :
         pair_seam(ma, span_particles(ma, a, seam.a.span), mb, span_particles(mb, b, seam.b.span),
                   seam.same_direction)) {
      s.pairs.emplace_back(point_of(a.name, pa), point_of(b.name, pb));
    }
    out.sewings.push_back(std::move(s));
  }
  for (const ConstraintPoint& c : garment.constraints) {
    const PieceMesh& m = meshes.at(c.piece);
    const Vec2 at = c.point_cm - shift.at(c.piece);
    std::size_t best = 0;
    for (std::size_t k = 1; k < m.positions.size(); ++k) {
      if ((m.positions[k] - at).squaredNorm() < (m.positions[best] - at).squaredNorm()) {
        best = k;
      }
    }
    out.constraints.push_back({c.piece, point_of(c.piece, static_cast<int>(best)), c.landmark});
  }
  for (const Piece& piece : garment.pieces) {
    if (piece.arrangement) out.arrangements.push_back({piece.name, *piece.arrangement});
  }
  return out;
}

Garment cloth_to_garment(const ClothGarment& cloth, double h) {
  Garment g;
  g.name = cloth.name;
  g.fabric = cloth.fabric;
  // Each piece's nodes settled (in their stored frame, whose grid index
  // (0, 0) is the file's `origin`), and the outline vertex of each boundary
  // grid point.
  std::map<std::string, SettledNodes> settled;
  std::map<std::string, std::map<std::pair<int, int>, int>> vertex_of;
  for (const ClothPiece& cp : cloth.pieces) {
    const SettledNodes& s =
        settled.emplace(cp.name, settle_cloth_nodes(cloth_piece_nodes(cp, h), h)).first->second;
    Piece p;
    p.name = cp.name;
    p.outline = s.outline;
    auto& vertices = vertex_of[cp.name];
    for (std::size_t v = 0; v < s.read_back.boundary.size(); ++v) {
      const auto& gp = s.read_back.grid[static_cast<std::size_t>(s.read_back.boundary[v])];
      vertices[{gp[1], gp[0]}] = static_cast<int>(v);
    }
    for (const ClothArrangement& a : cloth.arrangements) {
      if (a.piece == cp.name) p.arrangement = a.arrangement;
    }
    g.pieces.push_back(std::move(p));
  }
  // A file's grid point in the settled frame, and its place there.
  const auto settled_key = [&](const std::string& piece, ClothPoint q) {
    const auto& origin = settled.at(piece).origin;
    return ClothPoint{q.y - origin[1], q.x - origin[0]};
  };
  const auto place = [&](const std::string& piece, ClothPoint file_point) {
    const ClothPoint q = settled_key(piece, file_point);
    if (const auto it = settled.at(piece).nodes.find({q.x, q.y});
        it != settled.at(piece).nodes.end()) {
      return it->second.position;
    }
    return Vec2(q.x * h, q.y * h);  // a node settling dropped: its grid point
  };
  for (std::size_t k = 0; k < cloth.sewings.size(); ++k) {
    const ClothSewing& s = cloth.sewings[k];
    if (s.pairs.size() < 2) continue;
    // A sewn grid point's outline vertex: itself when it is on the boundary
    // loop, else (where the loop was cut short, e.g. at a vertex two boundary
    // edges share) the nearest loop vertex within a grid spacing and a half.
    auto vertex = [&](const std::string& piece, ClothPoint file_point) {
      const ClothPoint q = settled_key(piece, file_point);
      const auto& vertices = vertex_of[piece];
      if (const auto it = vertices.find({q.y, q.x}); it != vertices.end()) return it->second;
      const Piece& p = *g.find_piece(piece);
      const Vec2 at = place(piece, file_point);
      int best = -1;
      for (int v = 0; v < static_cast<int>(p.outline.size()); ++v) {
        if (best < 0 || (p.outline[static_cast<std::size_t>(v)] - at).squaredNorm() <
                            (p.outline[static_cast<std::size_t>(best)] - at).squaredNorm()) {
          best = v;
        }
      }
      if (best < 0 || (p.outline[static_cast<std::size_t>(best)] - at).norm() > 1.5 * h) {
        throw InputError("sewing " + std::to_string(k + 1) + " between '" + s.first + "' and '" +
                         s.second + "': grid point (" + std::to_string(file_point.y) + ", " +
                         std::to_string(file_point.x) + ") of '" + piece +
                         "' is not on its boundary, so it has no outline span");
      }
      return best;
    };
    // The records follow the seam from one end to the other; along them each
    // side's outline vertices run forward or backward.
    const int a0 = vertex(s.first, s.pairs.front().first);
    const int a1 = vertex(s.first, s.pairs.back().first);
    const int b0 = vertex(s.second, s.pairs.front().second);
    const int b1 = vertex(s.second, s.pairs.back().second);
    const auto forward = [&](const std::string& piece, int v0, int v1) {
      const int n = static_cast<int>(g.find_piece(piece)->outline.size());
      return (v1 - v0 + n) % n <= n / 2;
    };
    const bool forward_a = forward(s.first, a0, vertex(s.first, s.pairs[1].first));
    const bool forward_b = forward(s.second, b0, vertex(s.second, s.pairs[1].second));
    Seam seam;
    seam.name = "sewing" + std::to_string(k + 1);
    seam.a = {s.first, forward_a ? OutlineSpan{a0, a1} : OutlineSpan{a1, a0}};
    seam.b = {s.second, forward_b ? OutlineSpan{b0, b1} : OutlineSpan{b1, b0}};
    // a's start meets b's end when the two sides run opposite ways.
    seam.same_direction = forward_a == forward_b;
    g.seams.push_back(seam);
  }
  for (const ClothConstraint& c : cloth.constraints) {
    g.constraints.push_back({c.piece, place(c.piece, c.point), c.landmark});
  }
  return g;
}

}  // namespace toile
