#include "toile/avatar/landmarks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "toile/avatar/convex_hull.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// One closed contour of a plane section, in the plane's coordinates (u, v)
// and in 3D.
struct Contour {
  std::vector<Vector2d> points;
  std::vector<Vector3d> points3;
  double area = 0;  // m², unsigned
  Vector2d centroid = Vector2d::Zero();
  Vector3d centroid3 = Vector3d::Zero();
  double min_u = 0, max_u = 0;

  bool contains(const Vector2d& q) const {  // even-odd rule
    bool inside = false;
    for (size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
      const Vector2d& a = points[i];
      const Vector2d& b = points[j];
      if ((a.y() > q.y()) != (b.y() > q.y()) &&
          q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
        inside = !inside;
    }
    return inside;
  }
};

// Plane sections of a mesh: each triangle the plane crosses gives a segment
// between two crossed edges; segments are chained through their shared edges
// into closed contours (a closed manifold gives closed loops).
class Slicer {
 public:
  // Triangles are bucketed by height (every bucket they reach), so a
  // horizontal slice visits only the triangles near its height.
  explicit Slicer(const TriangleMesh& mesh) : mesh_(mesh), distance_(mesh.positions.size()) {
    const Eigen::AlignedBox3d box = mesh_bounds(mesh);
    bottom_ = box.min().y();
    bucket_height_ = std::max(box.sizes().y(), 1e-9) / kBuckets;
    std::vector<std::vector<int>> buckets(kBuckets);
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (int c : mesh.triangles[t]) {
        lo = std::min(lo, mesh.positions[static_cast<size_t>(c)].y());
        hi = std::max(hi, mesh.positions[static_cast<size_t>(c)].y());
      }
      for (int b = bucket(lo); b <= bucket(hi); ++b)
        buckets[static_cast<size_t>(b)].push_back(static_cast<int>(t));
    }
    bucket_start_.push_back(0);
    for (const auto& b : buckets) {
      bucket_triangles_.insert(bucket_triangles_.end(), b.begin(), b.end());
      bucket_start_.push_back(bucket_triangles_.size());
    }
    all_triangles_.resize(mesh.triangles.size());
    for (size_t t = 0; t < all_triangles_.size(); ++t) all_triangles_[t] = static_cast<int>(t);
  }

  std::vector<Contour> horizontal(double y) {
    const size_t b = static_cast<size_t>(bucket(y));
    const std::span<const int> triangles(bucket_triangles_.data() + bucket_start_[b],
                                         bucket_start_[b + 1] - bucket_start_[b]);
    for (int t : triangles)
      for (int c : mesh_.triangles[static_cast<size_t>(t)])
        distance_[static_cast<size_t>(c)] = mesh_.positions[static_cast<size_t>(c)].y() - y;
    return slice_triangles(triangles, Vector3d(0, y, 0), Vector3d::UnitX(), Vector3d::UnitZ());
  }

  std::vector<Contour> slice(const Vector3d& origin, const Vector3d& normal, const Vector3d& u,
                             const Vector3d& v) {
    for (size_t i = 0; i < mesh_.positions.size(); ++i)
      distance_[i] = normal.dot(mesh_.positions[i] - origin);
    return slice_triangles(all_triangles_, origin, u, v);
  }

 private:
  static constexpr int kBuckets = 256;

  int bucket(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - bottom_) / bucket_height_)), 0,
                      kBuckets - 1);
  }

  // Chains the segments of the given triangles (distance_ set for their
  // vertices) into contours.
  std::vector<Contour> slice_triangles(std::span<const int> triangles, const Vector3d& origin,
                                       const Vector3d& u, const Vector3d& v) {
    crossing_.clear();
    points_.clear();
    links_.clear();
    auto node = [&](int a, int b) {
      if (a > b) std::swap(a, b);
      const uint64_t key = (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
      const auto [it, inserted] = crossing_.try_emplace(key, static_cast<int>(points_.size()));
      if (inserted) {
        const double da = distance_[static_cast<size_t>(a)], db = distance_[static_cast<size_t>(b)];
        const double t = da / (da - db);
        points_.push_back(mesh_.positions[static_cast<size_t>(a)] +
                          t * (mesh_.positions[static_cast<size_t>(b)] -
                               mesh_.positions[static_cast<size_t>(a)]));
        links_.push_back({-1, -1});
      }
      return it->second;
    };
    for (int index : triangles) {
      const auto& t = mesh_.triangles[static_cast<size_t>(index)];
      std::array<bool, 3> above{};
      for (size_t c = 0; c < 3; ++c) above[c] = distance_[static_cast<size_t>(t[c])] >= 0.0;
      if (above[0] == above[1] && above[1] == above[2]) continue;
      std::array<int, 2> ends{};
      int n = 0;
      for (size_t c = 0; c < 3; ++c)
        if (above[c] != above[(c + 1) % 3])
          ends[static_cast<size_t>(n++)] = node(t[c], t[(c + 1) % 3]);
      link(ends[0], ends[1]);
      link(ends[1], ends[0]);
    }
    // Walk the chains; a node already visited ends a chain.
    std::vector<char> visited(points_.size(), 0);
    std::vector<Contour> contours;
    for (size_t start = 0; start < points_.size(); ++start) {
      if (visited[start]) continue;
      Contour contour;
      int previous = -1, current = static_cast<int>(start);
      while (current >= 0 && !visited[static_cast<size_t>(current)]) {
        visited[static_cast<size_t>(current)] = 1;
        contour.points3.push_back(points_[static_cast<size_t>(current)]);
        const auto& l = links_[static_cast<size_t>(current)];
        const int next = l[0] != previous ? l[0] : l[1];
        previous = current;
        current = next;
      }
      if (contour.points3.size() < 3) continue;
      finish(contour, origin, u, v);
      contours.push_back(std::move(contour));
    }
    return contours;
  }

  void link(int a, int b) {
    auto& l = links_[static_cast<size_t>(a)];
    (l[0] < 0 ? l[0] : l[1]) = b;
  }

  static void finish(Contour& c, const Vector3d& origin, const Vector3d& u, const Vector3d& v) {
    double area2 = 0;
    Vector2d weighted = Vector2d::Zero();
    for (const Vector3d& p : c.points3) c.points.emplace_back(u.dot(p - origin), v.dot(p - origin));
    for (size_t i = 0; i < c.points.size(); ++i) {
      const Vector2d& a = c.points[i];
      const Vector2d& b = c.points[(i + 1) % c.points.size()];
      const double cross = a.x() * b.y() - b.x() * a.y();
      area2 += cross;
      weighted += cross * (a + b);
    }
    c.area = std::abs(area2) / 2;
    c.centroid = std::abs(area2) > 1e-14 ? Vector2d(weighted / (3 * area2)) : c.points.front();
    c.centroid3 = origin + c.centroid.x() * u + c.centroid.y() * v;
    c.min_u = c.max_u = c.points.front().x();
    for (const Vector2d& p : c.points) {
      c.min_u = std::min(c.min_u, p.x());
      c.max_u = std::max(c.max_u, p.x());
    }
  }

  const TriangleMesh& mesh_;
  std::vector<double> distance_;
  std::unordered_map<uint64_t, int> crossing_;
  std::vector<Vector3d> points_;
  std::vector<std::array<int, 2>> links_;
  double bottom_ = 0, bucket_height_ = 1;
  std::vector<int> bucket_triangles_, all_triangles_;
  std::vector<size_t> bucket_start_;
};

[[noreturn]] void not_a_body(const std::string& why) {
  throw InputError(
      "find_landmarks: the mesh does not look like a standing body (metres, y up, facing +z, "
      "arms apart from the torso): " +
      why);
}

// Where the line through `from` along `direction` (both in plane
// coordinates) leaves the contour farthest from `from`.
Vector3d contour_point_towards(const Contour& c, const Vector2d& from, const Vector2d& direction,
                               const Vector3d& origin, const Vector3d& u, const Vector3d& v) {
  const Vector2d normal(-direction.y(), direction.x());
  double best = -1;
  Vector2d hit = from;
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Vector2d& a = c.points[i];
    const Vector2d& b = c.points[(i + 1) % c.points.size()];
    const double da = normal.dot(a - from), db = normal.dot(b - from);
    if ((da >= 0) == (db >= 0)) continue;
    const Vector2d q = a + (da / (da - db)) * (b - a);
    const double along = direction.dot(q - from);
    if (along > best) best = along, hit = q;
  }
  return origin + hit.x() * u + hit.y() * v;
}

// For each vertex, the vertices sharing an edge with it.
std::vector<std::vector<int>> vertex_neighbours(const TriangleMesh& mesh) {
  std::vector<std::vector<int>> neighbours(mesh.positions.size());
  for (const auto& t : mesh.triangles)
    for (size_t c = 0; c < 3; ++c) {
      neighbours[static_cast<size_t>(t[c])].push_back(t[(c + 1) % 3]);
      neighbours[static_cast<size_t>(t[(c + 1) % 3])].push_back(t[c]);
    }
  return neighbours;
}

// The vertices satisfying `keep` that are connected through such vertices
// (along mesh edges) to the one of them nearest `seed`; none if none does.
template <class Keep>
std::vector<int> connected_part(const TriangleMesh& mesh,
                                const std::vector<std::vector<int>>& neighbours,
                                const Vector3d& seed, Keep&& keep) {
  int start = -1;
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (keep(static_cast<int>(i)) &&
        (start < 0 || (mesh.positions[i] - seed).squaredNorm() <
                          (mesh.positions[static_cast<size_t>(start)] - seed).squaredNorm()))
      start = static_cast<int>(i);
  if (start < 0) return {};
  std::vector<char> reached(mesh.positions.size(), 0);
  std::vector<int> part{start};
  reached[static_cast<size_t>(start)] = 1;
  for (size_t next = 0; next < part.size(); ++next)
    for (int n : neighbours[static_cast<size_t>(part[next])])
      if (!reached[static_cast<size_t>(n)] && keep(n)) {
        reached[static_cast<size_t>(n)] = 1;
        part.push_back(n);
      }
  return part;
}

class BodySections {
 public:
  explicit BodySections(const TriangleMesh& body) : slicer_(body) {
    const Eigen::AlignedBox3d box = mesh_bounds(body);
    bottom_ = box.min().y();
    height_ = box.sizes().y();
    centre_x_ = box.center().x();
  }

  double bottom() const { return bottom_; }
  double height() const { return height_; }
  double centre_x() const { return centre_x_; }

  std::vector<Contour> at(double y) { return slicer_.horizontal(y); }

  std::vector<Contour> across(const Vector3d& origin, const Vector3d& normal, Vector3d& u,
                              Vector3d& v) {
    u = normal.cross(Vector3d::UnitZ());
    if (u.norm() < 1e-6) u = normal.cross(Vector3d::UnitX());
    u.normalize();
    v = normal.cross(u).normalized();
    return slicer_.slice(origin, normal, u, v);
  }

  // The torso: the largest contour spanning the centre line.
  std::optional<Contour> torso(double y) {
    std::optional<Contour> best;
    for (Contour& c : at(y))
      if (c.min_u < centre_x_ && c.max_u > centre_x_ && (!best || c.area > best->area))
        best = std::move(c);
    return best;
  }

  // How far the torso contour reaches to one side (+1 left, −1 right) of the
  // centre line, and the point there (plane coordinates x, z).
  double reach(const Contour& torso, int side, Vector2d* where = nullptr) const {
    double best = -std::numeric_limits<double>::max();
    for (const Vector2d& p : torso.points)
      if (side * (p.x() - centre_x_) > best) {
        best = side * (p.x() - centre_x_);
        if (where) *where = p;
      }
    return best;
  }

  // A leg's contour: below the crotch, the contour on that side nearest the
  // centre line (hands hang farther out).
  std::optional<Contour> leg(double y, int side) {
    std::optional<Contour> best;
    for (Contour& c : at(y)) {
      if (c.min_u < centre_x_ && c.max_u > centre_x_) continue;
      if (side * (c.centroid.x() - centre_x_) <= 0 || c.area < 4e-4) continue;
      if (!best || std::abs(c.centroid.x() - centre_x_) < std::abs(best->centroid.x() - centre_x_))
        best = std::move(c);
    }
    return best;
  }

 private:
  Slicer slicer_;
  double bottom_ = 0, height_ = 0, centre_x_ = 0;
};

// Bisection on a predicate false at lo and true at hi.
template <class Predicate>
double bisect(double lo, double hi, Predicate&& predicate, int iterations = 12) {
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    (predicate(mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

void add_section_points(Landmarks& l, const std::string& name, const Contour& c, double y) {
  const Vector3d origin(0, y, 0);
  const Vector3d u = Vector3d::UnitX(), v = Vector3d::UnitZ();
  l.points[name] = c.centroid3;
  l.points[name + "_front"] = contour_point_towards(c, c.centroid, Vector2d(0, 1), origin, u, v);
  l.points[name + "_back"] = contour_point_towards(c, c.centroid, Vector2d(0, -1), origin, u, v);
  l.points[name + "_left"] = contour_point_towards(c, c.centroid, Vector2d(1, 0), origin, u, v);
  l.points[name + "_right"] = contour_point_towards(c, c.centroid, Vector2d(-1, 0), origin, u, v);
  l.girths_cm[name] = 100 * convex_hull_perimeter(c.points);
}

// The highest point of the body's surface straight below (x, ·, z) that
// lies lower than `below_y`: where a vertical line first meets the body
// from above. Nothing there: none.
std::optional<Vector3d> surface_top(const TriangleMesh& mesh, double x, double z, double below_y) {
  std::optional<Vector3d> best;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.positions[static_cast<size_t>(t[0])];
    const Vector3d& b = mesh.positions[static_cast<size_t>(t[1])];
    const Vector3d& c = mesh.positions[static_cast<size_t>(t[2])];
    // Barycentric coordinates of (x, z) in the triangle's projection on xz.
    const double det = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
    if (std::abs(det) < 1e-14) continue;
    const double u = ((x - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (z - a.z())) / det;
    const double v = ((b.x() - a.x()) * (z - a.z()) - (x - a.x()) * (b.z() - a.z())) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const double y = a.y() + u * (b.y() - a.y()) + v * (c.y() - a.y());
    if (y < below_y && (!best || y > best->y())) best = Vector3d(x, y, z);
  }
  return best;
}

}  // namespace

const Eigen::Vector3d& Landmarks::at(const std::string& name) const {
  const auto it = points.find(name);
  if (it != points.end()) return it->second;
  std::string names;
  for (const auto& [key, point] : points) names += (names.empty() ? "" : ", ") + key;
  throw InputError("no landmark \"" + name + "\"; the landmarks are " +
                   (names.empty() ? "(none)" : names));
}

Landmarks find_landmarks(const TriangleMesh& body) {
  validate_mesh(body, "find_landmarks: body");
  if (body.triangles.empty()) not_a_body("it has no triangles");
  BodySections sections(body);
  const double H = sections.height(), y0 = sections.bottom(), cx = sections.centre_x();
  const Eigen::AlignedBox3d box = mesh_bounds(body);
  if (!(H > 0.5 && H < 3.0))
    not_a_body("its height is " + std::to_string(H) + " (expected 0.5 to 3 m)");
  if (box.sizes().x() > 1.3 * H || box.sizes().z() > 0.6 * H)
    not_a_body("it is wider or deeper than tall");

  // Levels every H/300 from 2% to 98% of the height.
  constexpr int kLevels = 300;
  const double step = H / kLevels;
  auto level_y = [&](int k) { return y0 + k * step; };
  auto fraction = [&](double f) { return static_cast<int>(std::lround(f * kLevels)); };

  // Crotch: going up from 30% of the height, the first section spanning the
  // centre line; refined by bisection.
  // (The joined section must persist 3% of the height upward: a web between
  // the thighs is no crotch.)
  int crotch_k = -1;
  for (int k = fraction(0.30); k <= fraction(0.65) && crotch_k < 0; ++k) {
    bool joined = true;
    for (int j = k; j <= k + fraction(0.03) && joined; ++j)
      joined = sections.torso(level_y(j)).has_value();
    if (joined) crotch_k = k;
  }
  if (crotch_k <= fraction(0.30))
    not_a_body("no two legs joining at a crotch between 30% and 65% of the height");
  for (int side : {1, -1})
    if (!sections.leg(level_y(crotch_k - 2), side))
      not_a_body(std::string("no ") + (side > 0 ? "left" : "right") + " leg");
  const double crotch_y = bisect(level_y(crotch_k - 1), level_y(crotch_k),
                                 [&](double y) { return sections.torso(y).has_value(); });

  // Torso sections from the crotch up, cached per level.
  std::vector<std::optional<Contour>> torso(kLevels + 1);
  for (int k = crotch_k; k <= fraction(0.99); ++k)
    torso[static_cast<size_t>(k)] = sections.torso(level_y(k));
  auto torso_at = [&](int k) -> const Contour& {
    if (!torso[static_cast<size_t>(k)])
      not_a_body("the torso section at y = " + std::to_string(level_y(k)) + " is missing");
    return *torso[static_cast<size_t>(k)];
  };
  auto girth = [&](int k) { return convex_hull_perimeter(torso_at(k).points); };

  Landmarks result;
  // (The first joined sections can be lopsided; the axis is taken a little higher.)
  const Contour& above_crotch = torso_at(crotch_k + fraction(0.01));
  result.points["crotch"] =
      Vector3d(above_crotch.centroid3.x(), crotch_y, above_crotch.centroid3.z());

  // Armpits: the torso's reach to a side jumps where the arm joins it.
  std::array<int, 2> armpit_k{};
  std::array<double, 2> armpit_y{};
  // The arm just below its armpit: a point on its outside and its section's centroid.
  std::array<std::optional<Vector3d>, 2> arm_seed{};
  std::array<Vector3d, 2> arm_start{};
  constexpr double kJump = 0.02;  // m per level; a torso's side never moves this fast
  for (int s = 0; s < 2; ++s) {
    const int side = s == 0 ? 1 : -1;
    int found = -1;
    for (int k = crotch_k + fraction(0.08); k <= fraction(0.95); ++k)
      if (sections.reach(torso_at(k), side) - sections.reach(torso_at(k - 1), side) > kJump) {
        found = k;
        break;
      }
    if (found < 0)
      not_a_body(std::string("no ") + (side > 0 ? "left" : "right") +
                 " armpit (arms must be apart from the torso)");
    Vector2d below_point = Vector2d::Zero();
    const double below = sections.reach(torso_at(found - 1), side, &below_point);
    const double y = bisect(level_y(found - 1), level_y(found), [&](double yy) {
      const auto t = sections.torso(yy);
      return t && sections.reach(*t, side) > below + 0.5 * kJump;
    });
    // The junction's lowest point: halfway across the gap between the torso
    // and the arm's contour just below.
    // That contour is the arm's, just below its junction: its outermost
    // point seeds the arm (see the arms below).
    Vector2d point = below_point;
    double best_gap = std::numeric_limits<double>::max();
    std::optional<Vector2d> arm_outside;
    for (const Contour& c : sections.at(level_y(found - 1))) {
      if (side * (c.centroid.x() - cx) <= below) continue;
      bool nearest = false;
      for (const Vector2d& p : c.points) {
        const double gap = (p - below_point).norm();
        if (gap < best_gap) best_gap = gap, point = 0.5 * (p + below_point), nearest = true;
      }
      if (nearest) {
        arm_start[static_cast<size_t>(s)] = c.centroid3;
        arm_outside = c.points.front();
        for (const Vector2d& p : c.points)
          if (side * p.x() > side * arm_outside->x()) arm_outside = p;
      }
    }
    result.points[side > 0 ? "armpit_left" : "armpit_right"] = Vector3d(point.x(), y, point.y());
    armpit_k[static_cast<size_t>(s)] = found;
    armpit_y[static_cast<size_t>(s)] = y;
    if (arm_outside)
      arm_seed[static_cast<size_t>(s)] =
          Vector3d(arm_outside->x(), level_y(found - 1), arm_outside->y());
  }
  const int armpit_low_k = std::min(armpit_k[0], armpit_k[1]);
  const int armpit_high_k = std::max(armpit_k[0], armpit_k[1]);
  const double armpit_low_y = std::min(armpit_y[0], armpit_y[1]);

  // Neck: the narrowest section above the armpits, below the head.
  int neck_k = -1;
  for (int k = armpit_high_k + fraction(0.02); k <= fraction(0.91); ++k)
    if (neck_k < 0 || girth(k) < girth(neck_k)) neck_k = k;
  if (neck_k < 0) not_a_body("no neck above the armpits");
  add_section_points(result, "neck", torso_at(neck_k), level_y(neck_k));
  for (const char* drop : {"neck_left", "neck_right"}) result.points.erase(drop);

  // Shoulders: on the front outline (the torso's reach per level) from the
  // armpit to the neck, the sharpest turn away from the neck (the acromion,
  // where the arm's top line meets the shoulder slope).
  for (int s = 0; s < 2; ++s) {
    const int side = s == 0 ? 1 : -1;
    const int first = armpit_k[static_cast<size_t>(s)];
    std::vector<Vector2d> outline;  // (reach, y)
    for (int k = first; k <= neck_k; ++k)
      outline.emplace_back(sections.reach(torso_at(k), side), level_y(k));
    const double reach_neck = outline.back().x(), reach_arm = outline.front().x();
    int corner = -1;
    if (reach_arm - reach_neck > 0.35 * H) {
      // T-pose: the arm's top is level; take the outline where it leaves
      // the arm, above the armpit.
      const double armpit_reach =
          side * (result.points[side > 0 ? "armpit_left" : "armpit_right"].x() - cx);
      for (size_t i = 0; i < outline.size(); ++i)
        if (outline[i].x() > armpit_reach + 0.02) corner = static_cast<int>(i);
    } else {
      const double eligible = reach_neck + 0.3 * (reach_arm - reach_neck);
      const int w = std::max(2, static_cast<int>(std::lround(0.012 * H / step)));
      double sharpest = 0;
      for (int i = w; i + w < static_cast<int>(outline.size()); ++i) {
        if (outline[static_cast<size_t>(i)].x() < eligible) continue;
        const Vector2d a =
            (outline[static_cast<size_t>(i)] - outline[static_cast<size_t>(i - w)]).normalized();
        const Vector2d b =
            (outline[static_cast<size_t>(i + w)] - outline[static_cast<size_t>(i)]).normalized();
        const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        if (turn > sharpest) sharpest = turn, corner = i;
      }
    }
    if (corner < 0) not_a_body(std::string("no ") + (side > 0 ? "left" : "right") + " shoulder");
    const int k = first + corner;
    Vector2d where = Vector2d::Zero();
    sections.reach(torso_at(k), side, &where);
    result.points[side > 0 ? "shoulder_left" : "shoulder_right"] =
        Vector3d(where.x(), level_y(k), where.y());
  }

  // Across the back: a tape from shoulder point to shoulder point over the
  // back, along the section at the lower shoulder point's level.
  {
    const Vector3d& left = result.points["shoulder_left"];
    const Vector3d& right = result.points["shoulder_right"];
    const double y = std::min(left.y(), right.y());
    const auto section = sections.torso(y);
    if (!section) not_a_body("no torso section at the shoulders");
    const std::vector<Vector2d>& pts = section->points;
    auto nearest = [&](const Vector3d& p) {
      size_t best = 0;
      for (size_t i = 1; i < pts.size(); ++i)
        if ((pts[i] - Vector2d(p.x(), p.z())).squaredNorm() <
            (pts[best] - Vector2d(p.x(), p.z())).squaredNorm())
          best = i;
      return best;
    };
    // The two arcs between the shoulder points; the back's lies farther back (−z).
    const size_t a = nearest(left), b = nearest(right);
    double length[2] = {0, 0}, depth[2] = {0, 0};
    int count[2] = {0, 0};
    for (size_t i = a; i != b; i = (i + 1) % pts.size()) {
      length[0] += (pts[(i + 1) % pts.size()] - pts[i]).norm();
      depth[0] += pts[i].y(), ++count[0];
    }
    for (size_t i = b; i != a; i = (i + 1) % pts.size()) {
      length[1] += (pts[(i + 1) % pts.size()] - pts[i]).norm();
      depth[1] += pts[i].y(), ++count[1];
    }
    const bool first_is_back =
        count[0] > 0 && (count[1] == 0 || depth[0] / count[0] < depth[1] / count[1]);
    result.girths_cm["across_back"] = 100 * length[first_is_back ? 0 : 1];
  }

  // The shoulder line on top of each shoulder: its inner end just beside the
  // neck (the high point shoulder of pattern cutting, where a bodice's
  // shoulder seam meets its neckline) and its middle halfway from there to
  // the shoulder point, where a strap or a shoulder seam rests.
  for (int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_left" : "_right";
    const Vector3d& shoulder = result.points["shoulder" + suffix];
    const Contour& neck = torso_at(neck_k);
    const double neck_side = cx + side * (sections.reach(neck, side) + 0.005 * H);
    auto top_at = [&](double x, const char* what) {
      const double z = neck.centroid3.z() + (x - neck_side) / (shoulder.x() - neck_side) *
                                                (shoulder.z() - neck.centroid3.z());
      const auto top = surface_top(body, x, z, level_y(neck_k));
      if (!top)
        not_a_body(std::string("no ") + what + " on the " + (side > 0 ? "left" : "right") +
                   " shoulder");
      return *top;
    };
    result.points["neck_shoulder" + suffix] = top_at(neck_side, "high point");
    result.points["mid_shoulder" + suffix] = top_at(0.5 * (neck_side + shoulder.x()), "top");
  }

  // Bust: going down from the armpits, the first peak of the torso's front
  // (its most forward point per level) that stands out over ±1.2% of the
  // height; a ribcage or belly lower down can be more forward than a small
  // bust. No peak: the most forward level.
  const double torso_span = armpit_low_y - crotch_y;
  const int band_low =
      static_cast<int>(std::lround((armpit_low_y - 0.35 * torso_span - y0) / step));
  const int band_high = armpit_low_k - fraction(0.01);
  auto front_of = [&](int k) {
    double front = -std::numeric_limits<double>::max();
    for (const Vector2d& p : torso_at(k).points) front = std::max(front, p.y());
    return front;
  };
  auto back_of = [&](int k) {
    double back = std::numeric_limits<double>::max();
    for (const Vector2d& p : torso_at(k).points) back = std::min(back, p.y());
    return back;
  };
  if (band_high <= band_low) not_a_body("no chest between the crotch and the armpits");
  std::vector<double> fronts;
  for (int k = band_low; k <= band_high; ++k) fronts.push_back(front_of(k));
  const int w = std::max(2, fraction(0.012));
  int bust_k = -1;
  for (int i = static_cast<int>(fronts.size()) - 1 - w; i >= w && bust_k < 0; --i) {
    bool peak = fronts[static_cast<size_t>(i)] > fronts[static_cast<size_t>(i + w)] + 0.002 &&
                fronts[static_cast<size_t>(i)] > fronts[static_cast<size_t>(i - w)] + 0.002;
    for (int j = i - w; j <= i + w && peak; ++j)
      peak = fronts[static_cast<size_t>(j)] <= fronts[static_cast<size_t>(i)];
    if (peak) bust_k = band_low + i;
  }
  if (bust_k < 0)
    bust_k = band_low +
             static_cast<int>(std::max_element(fronts.begin(), fronts.end()) - fronts.begin());
  const double bust_front = front_of(bust_k);
  add_section_points(result, "bust", torso_at(bust_k), level_y(bust_k));
  // Chest: the fullest torso section from the bust up to the armpits, a
  // tape under the arms. A bodice must pass round it as well as the bust;
  // on many bodies (shoulder blades, the arms' roots) it is the larger.
  {
    double chest = 0;
    for (int k = bust_k; k < armpit_low_k; ++k) chest = std::max(chest, girth(k));
    result.girths_cm["chest"] = 100 * chest;
  }

  // Waist: the narrowest section between crotch and bust.
  const double lower_span = level_y(bust_k) - crotch_y;
  int waist_k = -1;
  for (int k = static_cast<int>(std::lround((crotch_y + 0.35 * lower_span - y0) / step));
       k <= static_cast<int>(std::lround((level_y(bust_k) - 0.15 * lower_span - y0) / step)); ++k)
    if (waist_k < 0 || girth(k) < girth(waist_k)) waist_k = k;
  add_section_points(result, "waist", torso_at(waist_k), level_y(waist_k));

  // Underbust: going up from the waist, where the front rises above the
  // ribcage toward the bust (a third of the way); flat chests: 27% of the way
  // from bust down to waist.
  {
    std::vector<double> front;
    for (int k = waist_k; k <= bust_k; ++k) {
      front.push_back(front_of(k));
    }
    const double base = *std::min_element(front.begin(), front.end());
    int underbust_k = bust_k - static_cast<int>(std::lround(0.27 * (bust_k - waist_k)));
    if (bust_front - base > 0.01)
      for (int k = bust_k; k >= waist_k; --k)
        if (front[static_cast<size_t>(k - waist_k)] <= base + 0.3 * (bust_front - base)) {
          underbust_k = k;
          break;
        }
    add_section_points(result, "underbust", torso_at(underbust_k), level_y(underbust_k));
  }

  // Hips: the fullest part of the seat, where the torso reaches farthest
  // back between crotch and waist (with the legs apart, the widest section is
  // at the crotch, spanning the thighs, which is no hip girth).
  int hips_k = -1;
  for (int k = crotch_k + fraction(0.01); k <= waist_k - fraction(0.03); ++k)
    if (hips_k < 0 || back_of(k) < back_of(hips_k)) hips_k = k;
  if (hips_k < 0) not_a_body("no hips between crotch and waist");
  add_section_points(result, "hips", torso_at(hips_k), level_y(hips_k));

  // Knees and ankles: the thinnest leg sections in their bands.
  for (int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_left" : "_right";
    // A band's end is no minimum (knees are often no thinner than the calf
    // below them): then the typical height, 28.5% (Drillis & Contini 1966).
    auto thinnest = [&](double from, double to, double typical, const std::string& name) {
      double best = std::numeric_limits<double>::max();
      int best_k = -1;
      for (int k = fraction(from); k <= fraction(to); ++k) {
        const auto leg = sections.leg(level_y(k), side);
        if (!leg) continue;
        const double g = convex_hull_perimeter(leg->points);
        if (g < best) best = g, best_k = k, result.points[name + suffix] = leg->centroid3;
      }
      if (best_k < 0) not_a_body("no " + name + suffix);
      if (best_k == fraction(from) || best_k == fraction(to)) {
        const auto leg = sections.leg(level_y(fraction(typical)), side);
        if (!leg) not_a_body("no " + name + suffix);
        result.points[name + suffix] = leg->centroid3;
      }
    };
    thinnest(0.25, 0.32, 0.285, "knee");
    thinnest(0.035, 0.12, 0.07, "ankle");
  }

  // Arms: from the shoulder joint (below and inside the shoulder point)
  // toward the hand's tip (the arm's vertex farthest from it), the arm's
  // centre line through its sections (below). The arm's vertices: those connected to the arm's
  // section just below the armpit without rising to that level (where arm
  // and torso part, so only the arm; a hand touching the body is no A-pose).
  // A T-pose arm barely dips below its armpit: then those connected to the
  // outermost vertex without coming nearer the centre than the armpit.
  const std::vector<std::vector<int>> neighbours = vertex_neighbours(body);
  for (int side : {1, -1}) {
    const std::string suffix = side > 0 ? "_left" : "_right";
    const size_t s = side > 0 ? 0 : 1;
    const Vector3d shoulder = result.points["shoulder" + suffix];
    const Vector3d joint = shoulder - Vector3d(side * 0.015 * H, 0.025 * H, 0);
    auto farthest = [&](const std::vector<int>& part) {
      Vector3d best = joint;
      for (int i : part)
        if ((body.positions[static_cast<size_t>(i)] - joint).norm() > (best - joint).norm())
          best = body.positions[static_cast<size_t>(i)];
      return best;
    };
    Vector3d tip = joint;
    if (arm_seed[s]) {
      const double cut_y = arm_seed[s]->y();
      const std::vector<int> arm = connected_part(body, neighbours, *arm_seed[s], [&](int i) {
        return body.positions[static_cast<size_t>(i)].y() < cut_y;
      });
      for (int i : arm)
        if (side * (body.positions[static_cast<size_t>(i)].x() - cx) <= 0)
          not_a_body("the " + std::string(side > 0 ? "left" : "right") +
                     " arm touches the body below its armpit");
      tip = farthest(arm);
    }
    if ((tip - joint).norm() < 0.2 * H) {
      const double armpit_reach = side * (result.points["armpit" + suffix].x() - cx);
      Vector3d outermost = joint;
      for (const Vector3d& p : body.positions)
        if (side * (p.x() - outermost.x()) > 0) outermost = p;
      tip = farthest(connected_part(body, neighbours, outermost, [&](int i) {
        return side * (body.positions[static_cast<size_t>(i)].x() - cx) > armpit_reach;
      }));
    }
    const double length = (tip - joint).norm();
    if (length < 0.2 * H) not_a_body("no " + std::string(side > 0 ? "left" : "right") + " arm");
    // The arm's centre line, followed from the armpit (T-pose: a quarter of
    // the way to the tip) in steps of 1% of the height: each next point is
    // the centroid of the arm's section across the current direction, so the
    // line bends with the elbow. Where the hand splits into fingers the
    // section is all the arm's contours near the line together.
    struct ArmSection {
      Vector3d centre;
      double girth = 0;  // m, convex hull perimeter
      double arc = 0;    // m along the centre line from the joint
    };
    auto arm_section = [&](const Vector3d& at,
                           const Vector3d& direction) -> std::optional<ArmSection> {
      Vector3d u, v;
      std::vector<Vector2d> points;
      Vector2d weighted = Vector2d::Zero();
      double area = 0;
      for (Contour& c : sections.across(at, direction, u, v)) {
        // An arm's section lies within 15 cm of the line; a tilted plane can
        // also cut the torso, or the arm where it joins the torso.
        bool small = true;
        for (const Vector2d& p : c.points) small = small && p.norm() < 0.15;
        if (!small || (!c.contains(Vector2d::Zero()) && c.centroid.norm() > 0.06)) continue;
        points.insert(points.end(), c.points.begin(), c.points.end());
        weighted += c.area * c.centroid;
        area += c.area;
      }
      if (area <= 0) return std::nullopt;
      const Vector2d centroid = weighted / area;
      return ArmSection{at + centroid.x() * u + centroid.y() * v,
                        convex_hull_perimeter(std::move(points)), 0};
    };
    const Vector3d start = arm_seed[s] && (arm_start[s] - joint).norm() < 0.5 * length
                               ? arm_start[s]
                               : Vector3d(joint + 0.25 * (tip - joint));
    std::vector<ArmSection> line{{joint, 0, 0}, {start, 0, (start - joint).norm()}};
    const double step_along = 0.01 * H;
    Vector3d direction = (tip - start).normalized();
    // A plane that still cuts the arm where it joins the torso gives no
    // section of the arm alone: the line goes on straight, up to 4 steps
    // (beyond the hand's tip there is none).
    Vector3d probe = start;
    for (int i = 0, misses = 0; i < 400 && misses < 4; ++i) {
      probe += step_along * direction;
      const auto next = arm_section(probe, direction);
      if (!next) {
        ++misses;
        continue;
      }
      misses = 0;
      const ArmSection& last = line.back();
      const Vector3d move = next->centre - last.centre;
      if (move.dot(direction) < 0.5 * step_along) break;
      direction = move.normalized();
      line.push_back({next->centre, next->girth, last.arc + move.norm()});
      probe = next->centre;
    }
    const double arm_length = line.back().arc + (tip - line.back().centre).norm();
    // The forearm narrows to the wrist and the hand is about as thin for a
    // while: the wrist is the first section (from the elbow) within 3% of the
    // thinnest between 60% and 86% of the arm's length.
    double thinnest = std::numeric_limits<double>::max();
    for (const ArmSection& a : line)
      if (a.arc >= 0.60 * arm_length && a.arc <= 0.86 * arm_length)
        thinnest = std::min(thinnest, a.girth);
    if (thinnest == std::numeric_limits<double>::max()) not_a_body("no wrist" + suffix);
    size_t wrist = 0;
    while (!(line[wrist].arc >= 0.60 * arm_length && line[wrist].girth <= 1.03 * thinnest)) ++wrist;
    result.points["wrist" + suffix] = line[wrist].centre;
    // The elbow: 55% of the way along the centre line from the joint to the
    // wrist (upper arm 0.186, forearm 0.146 of the height; Drillis & Contini
    // 1966).
    const double elbow_arc = 0.55 * line[wrist].arc;
    size_t after = 1;
    while (line[after].arc < elbow_arc) ++after;
    const ArmSection& a = line[after - 1];
    const ArmSection& b = line[after];
    const double t = (elbow_arc - a.arc) / std::max(b.arc - a.arc, 1e-12);
    result.points["elbow" + suffix] = a.centre + t * (b.centre - a.centre);
    // The upper arm's girth: its fullest section from the armpit to the
    // elbow, the fuller arm's.
    double upper_arm = 0;
    for (size_t i = 2; i < after; ++i) upper_arm = std::max(upper_arm, line[i].girth);
    double& fullest = result.girths_cm["upper_arm"];
    fullest = std::max(fullest, 100 * upper_arm);
  }
  return result;
}

void apply_landmark_overrides(Landmarks& landmarks, const std::filesystem::path& file) {
  const std::string text = read_file(file.string());
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
  if (!document.is_object() || !document.contains("landmarks") ||
      !document["landmarks"].is_object())
    throw InputError(file.string() +
                     ": expected an object {\"landmarks\": {\"name\": [x, y, z], ...}}");
  std::map<std::string, Vector3d> read;
  for (const auto& [name, value] : document["landmarks"].items()) {
    if (!value.is_array() || value.size() != 3)
      throw InputError(file.string() + ": landmarks." + name + ": expected [x, y, z] in metres");
    Vector3d p;
    for (int i = 0; i < 3; ++i) {
      const auto& c = value[static_cast<size_t>(i)];
      if (!c.is_number() || !std::isfinite(c.get<double>()))
        throw InputError(file.string() + ": landmarks." + name + "[" + std::to_string(i) +
                         "]: expected a finite number");
      p[i] = c.get<double>();
    }
    read[name] = p;
  }
  for (const auto& [name, p] : read) landmarks.points[name] = p;
}

}  // namespace toile
