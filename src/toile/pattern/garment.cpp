#include "toile/pattern/garment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <Eigen/Geometry>

#include "toile/error.hpp"
#include "toile/geometry/polygon.hpp"

namespace toile {

const Piece* Garment::find_piece(const std::string& piece_name) const {
  for (const Piece& p : pieces)
    if (p.name == piece_name) return &p;
  return nullptr;
}

std::optional<Vec3> own_position_cm(const Piece& piece, const Vec2& p) {
  if (!piece.translation_cm) return std::nullopt;
  const Vec3 r = piece.rotation_deg.value_or(Vec3::Zero()) * (std::numbers::pi / 180.0);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
          .toRotationMatrix();
  return Vec3(rotation * Vec3(p.x(), p.y(), 0.0) + *piece.translation_cm);
}

Piece grid_piece(const std::string& name, double spacing_cm,
                 const std::vector<std::array<int, 2>>& selected) {
  if (!(spacing_cm > 0 && spacing_cm <= 100)) {
    throw InputError("piece '" + name + "': grid spacing must be in (0, 100] cm");
  }
  Piece p;
  p.name = name;
  for (const auto& [i, j] : selected) {
    const Vec2 v(i * spacing_cm, j * spacing_cm);
    // Selecting the same point twice in a row (or closing on the first) adds nothing.
    if (!p.outline.empty() && (p.outline.back() - v).norm() == 0) continue;
    p.outline.push_back(v);
  }
  if (p.outline.size() > 1 && p.outline.front() == p.outline.back()) p.outline.pop_back();
  if (p.outline.size() < 3) {
    throw InputError("piece '" + name + "': select at least 3 distinct grid points");
  }
  if (outline_area(p.outline) < 0) std::reverse(p.outline.begin(), p.outline.end());
  const int n = static_cast<int>(p.outline.size());
  for (int k = 0; k < n; ++k) p.edges.push_back({"e" + std::to_string(k), {k, (k + 1) % n}});
  return p;
}

std::vector<NamedEdge> edges_between(std::vector<int> corners) {
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<NamedEdge> edges;
  if (corners.size() < 2) return edges;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    edges.push_back({"e" + std::to_string(k + 1), {corners[k], corners[(k + 1) % corners.size()]}});
  }
  return edges;
}

std::vector<Vec2> span_points(const Piece& piece, OutlineSpan span) {
  const int n = static_cast<int>(piece.outline.size());
  std::vector<Vec2> pts;
  if (n == 0) return pts;
  int i = span.from;
  pts.push_back(piece.outline[static_cast<std::size_t>(i)]);
  do {
    i = (i + 1) % n;
    pts.push_back(piece.outline[static_cast<std::size_t>(i)]);
  } while (i != span.to);
  return pts;
}

std::vector<Vec2> Dart::wedge() const {
  std::vector<Vec2> w = leg_a;
  w.insert(w.end(), leg_b.rbegin(), leg_b.rend() - 1);
  return w;
}

double Dart::closing_angle() const {
  const Vec2 a = leg_a.back() - apex(), b = leg_b.back() - apex();
  return std::atan2(b.x() * a.y() - b.y() * a.x(), b.dot(a));
}

std::optional<Dart> dart_of(const Piece& piece, const Seam& seam) {
  if (seam.a.piece != piece.name || seam.b.piece != piece.name) return std::nullopt;
  const OutlineSpan a = seam.a.span, b = seam.b.span;
  if (a.from == a.to || b.from == b.to) return std::nullopt;  // a whole outline
  Dart dart{span_points(piece, a), span_points(piece, b)};
  // Each leg from the apex outward.
  if (a.to == b.from || a.to == b.to) std::reverse(dart.leg_a.begin(), dart.leg_a.end());
  if (a.to == b.to || a.from == b.to) std::reverse(dart.leg_b.begin(), dart.leg_b.end());
  if (!(a.to == b.from || a.to == b.to || a.from == b.to || a.from == b.from)) return std::nullopt;
  if (dart.leg_a.back() == dart.apex() || dart.leg_b.back() == dart.apex()) return std::nullopt;
  return dart;
}

namespace {

// The point at arc length s (cm) along a polyline, clamped to its end.
Vec2 point_along(const std::vector<Vec2>& line, double s) {
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const double d = (line[k + 1] - line[k]).norm();
    if (s <= d) return line[k] + (d > 0 ? s / d : 0.0) * (line[k + 1] - line[k]);
    s -= d;
  }
  return line.back();
}

double polyline_length(const std::vector<Vec2>& line) {
  double length = 0;
  for (std::size_t k = 1; k < line.size(); ++k) length += (line[k] - line[k - 1]).norm();
  return length;
}

// A leg's points beyond arc length s, starting with the point at s.
std::vector<Vec2> beyond(const std::vector<Vec2>& line, double s) {
  std::vector<Vec2> out{point_along(line, s)};
  double at = 0;
  for (std::size_t k = 1; k < line.size(); ++k) {
    at += (line[k] - line[k - 1]).norm();
    if (at > s) out.push_back(line[k]);
  }
  return out;
}

// A leg's points up to arc length s, ending with the point at s.
std::vector<Vec2> up_to(const std::vector<Vec2>& line, double s) {
  std::vector<Vec2> out{line.front()};
  double at = 0;
  for (std::size_t k = 1; k < line.size(); ++k) {
    at += (line[k] - line[k - 1]).norm();
    if (at >= s) break;
    out.push_back(line[k]);
  }
  out.push_back(point_along(line, s));
  return out;
}

}  // namespace

DartWedges dart_wedges(const Garment& garment, const Piece& piece, double grid_cm) {
  DartWedges wedges;
  for (const Seam& seam : garment.seams) {
    const std::optional<Dart> dart = dart_of(piece, seam);
    if (!dart) continue;
    const double length = std::min(polyline_length(dart->leg_a), polyline_length(dart->leg_b));
    const double step = 0.1 * grid_cm;
    double s = step;
    while (s < length &&
           (point_along(dart->leg_a, s) - point_along(dart->leg_b, s)).norm() < 1.5 * grid_cm)
      s += step;
    if (s >= length) {
      wedges.bridged.push_back(dart->wedge());
      continue;
    }
    std::vector<Vec2> cut = beyond(dart->leg_a, s);
    const std::vector<Vec2> b = beyond(dart->leg_b, s);
    cut.insert(cut.end(), b.rbegin(), b.rend());
    wedges.cut.push_back(std::move(cut));
    std::vector<Vec2> tip = up_to(dart->leg_a, s);
    const std::vector<Vec2> tip_b = up_to(dart->leg_b, s);
    tip.insert(tip.end(), tip_b.rbegin(), tip_b.rend() - 1);
    wedges.bridged.push_back(std::move(tip));
  }
  return wedges;
}

double span_length(const Piece& piece, OutlineSpan span) {
  const std::vector<Vec2> pts = span_points(piece, span);
  double length = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) length += (pts[k] - pts[k - 1]).norm();
  return length;
}

double outline_area(const std::vector<Vec2>& outline) {
  return geometry::polygon_signed_area(outline);
}

SeamCheck check_seam(const Garment& garment, const Seam& seam) {
  const Piece* a = garment.find_piece(seam.a.piece);
  const Piece* b = garment.find_piece(seam.b.piece);
  return {a ? span_length(*a, seam.a.span) : 0.0, b ? span_length(*b, seam.b.span) : 0.0};
}

namespace {

void check_span(const Piece& piece, OutlineSpan span, const std::string& where) {
  const int n = static_cast<int>(piece.outline.size());
  if (span.from < 0 || span.from >= n || span.to < 0 || span.to >= n) {
    throw InputError(where + ": span " + std::to_string(span.from) + "–" + std::to_string(span.to) +
                     " is outside piece '" + piece.name + "' (" + std::to_string(n) +
                     " outline points)");
  }
}

}  // namespace

void validate_garment(const Garment& garment, double tolerance_cm) {
  const std::string g = "garment '" + garment.name + "'";
  if (garment.pieces.empty()) throw InputError(g + ": has no pieces");
  std::set<std::string> names;
  for (const Piece& p : garment.pieces) {
    const std::string where = g + ", piece '" + p.name + "'";
    if (!names.insert(p.name).second)
      throw InputError(g + ": two pieces are named '" + p.name + "'");
    if (p.outline.size() < 3) throw InputError(where + ": outline needs at least 3 points");
    for (const Vec2& v : p.outline) {
      if (!v.allFinite() || std::abs(v.x()) > 1e5 || std::abs(v.y()) > 1e5) {
        throw InputError(where + ": outline point is not finite or beyond ±1000 m");
      }
    }
    if (!(outline_area(p.outline) > 1e-6)) {
      throw InputError(where +
                       ": outline must enclose an area, counter-clockwise (its signed "
                       "area is " +
                       std::to_string(outline_area(p.outline)) + " cm²)");
    }
    for (const NamedEdge& e : p.edges) check_span(p, e.span, where + ", edge '" + e.name + "'");
  }
  for (std::size_t i = 0; i < garment.seams.size(); ++i) {
    const Seam& s = garment.seams[i];
    const std::string where =
        g + ", seam " + std::to_string(i + 1) + (s.name.empty() ? "" : " '" + s.name + "'");
    for (const SeamSide* side : {&s.a, &s.b}) {
      const Piece* p = garment.find_piece(side->piece);
      if (!p) throw InputError(where + ": no piece named '" + side->piece + "'");
      check_span(*p, side->span, where);
    }
    const SeamCheck c = check_seam(garment, s);
    if (c.mismatch_cm() > tolerance_cm) {
      throw InputError(where + ": its sides differ in length by " +
                       std::to_string(c.mismatch_cm()) + " cm (" + std::to_string(c.length_a_cm) +
                       " vs " + std::to_string(c.length_b_cm) + "), more than the tolerance of " +
                       std::to_string(tolerance_cm) + " cm");
    }
  }
  for (const ConstraintPoint& c : garment.constraints) {
    if (!garment.find_piece(c.piece)) {
      throw InputError(g + ": constraint point on unknown piece '" + c.piece + "'");
    }
    if (c.landmark.empty()) throw InputError(g + ": constraint point without a landmark");
  }
}

// ---- curved edges ------------------------------------------------------------

namespace {

// ⌈n⌉ segments, from 1 to 4096; compared before the cast, since an infinite
// or NaN n (a curve with a point at infinity) has no int value.
int segment_count(double n) {
  constexpr int kMaxSegments = 4096;
  if (!(n < kMaxSegments)) return kMaxSegments;
  return std::max(static_cast<int>(std::ceil(n)), 1);
}

// Segments for a curve whose second derivative is bounded by `curvature`
// (|B''| ≤ curvature) so that the chord error stays below the tolerance:
// error ≤ |B''| / (8 n²).
int segments_for(double second_derivative, double tolerance_cm) {
  return segment_count(std::sqrt(second_derivative / (8.0 * std::max(tolerance_cm, 1e-6))));
}

}  // namespace

std::vector<Vec2> flatten_quadratic(const Vec2& p0, const Vec2& c, const Vec2& p2,
                                    double tolerance_cm) {
  const int n = segments_for((2.0 * (p0 - 2.0 * c + p2)).norm(), tolerance_cm);
  std::vector<Vec2> pts;
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    pts.push_back((1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * c + t * t * p2);
  }
  return pts;
}

std::vector<Vec2> flatten_cubic(const Vec2& p0, const Vec2& c1, const Vec2& c2, const Vec2& p3,
                                double tolerance_cm) {
  // |B''| ≤ 6 · max(|p0 − 2c1 + c2|, |c1 − 2c2 + p3|).
  const double d = 6.0 * std::max((p0 - 2.0 * c1 + c2).norm(), (c1 - 2.0 * c2 + p3).norm());
  const int n = segments_for(d, tolerance_cm);
  std::vector<Vec2> pts;
  for (int k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / n, u = 1 - t;
    pts.push_back(u * u * u * p0 + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t * t * t * p3);
  }
  return pts;
}

std::vector<Vec2> flatten_arc(const Vec2& p0, const Vec2& p1, double radius, bool large_arc,
                              bool sweep, double tolerance_cm) {
  // SVG's endpoint-to-centre conversion (SVG 1.1, appendix F.6.5), with the
  // radius grown to half the chord when too small.
  const Vec2 mid = 0.5 * (p0 + p1), half = 0.5 * (p1 - p0);
  const double h = half.norm();
  if (h < 1e-12) return {p1};
  const double r = std::max(std::abs(radius), h);
  const double offset = std::sqrt(std::max(0.0, r * r - h * h));
  const Vec2 normal(-half.y() / h, half.x() / h);  // left of the chord
  const double sign = (large_arc != sweep) ? 1.0 : -1.0;
  const Vec2 centre = mid + sign * offset * normal;
  double a0 = std::atan2(p0.y() - centre.y(), p0.x() - centre.x());
  double a1 = std::atan2(p1.y() - centre.y(), p1.x() - centre.x());
  double delta = a1 - a0;
  if (sweep && delta < 0) delta += 2 * std::numbers::pi;
  if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
  // Chord error of an arc segment of angle θ: r(1 − cos(θ/2)).
  const double max_angle = 2.0 * std::acos(std::clamp(1.0 - tolerance_cm / r, -1.0, 1.0));
  const int n = segment_count(std::abs(delta) / std::max(max_angle, 1e-6));
  std::vector<Vec2> pts;
  for (int k = 1; k < n; ++k) {
    const double a = a0 + delta * k / n;
    pts.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  pts.push_back(p1);
  return pts;
}

void validate_garments(const std::vector<Garment>& garments, const std::string& file) {
  for (const Garment& g : garments) {
    try {
      validate_garment(g, std::numeric_limits<double>::infinity());
    } catch (const InputError& e) {
      throw InputError(file + ": " + e.what());
    }
  }
}

}  // namespace toile
