#include "toile/avatar/body_slicer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "toile/avatar/convex_hull.hpp"
#include "toile/geometry/polygon.hpp"

namespace toile {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

void finish(Contour& c, const Vector3d& origin, const Vector3d& u, const Vector3d& v) {
  for (const Vector3d& p : c.points3) c.points.emplace_back(u.dot(p - origin), v.dot(p - origin));
  double area2 = 0;
  Vector2d weighted = Vector2d::Zero();
  for (std::size_t i = 0; i < c.points.size(); ++i) {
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

}  // namespace

bool Contour::contains(const Vector2d& q) const {
  return geometry::polygon_contains(points, q);
}

double Contour::girth() const {
  return convex_hull_perimeter(points);
}

Slicer::Slicer(const TriangleMesh& mesh) : mesh_(mesh), distance_(mesh.positions.size()) {
  const Eigen::AlignedBox3d box = mesh_bounds(mesh);
  bottom_ = box.min().y();
  bucket_height_ = std::max(box.sizes().y(), 1e-9) / kBuckets;
  std::vector<std::vector<int>> buckets(kBuckets);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (int c : mesh.triangles[t]) {
      lo = std::min(lo, mesh.positions[static_cast<std::size_t>(c)].y());
      hi = std::max(hi, mesh.positions[static_cast<std::size_t>(c)].y());
    }
    for (int b = bucket(lo); b <= bucket(hi); ++b)
      buckets[static_cast<std::size_t>(b)].push_back(static_cast<int>(t));
  }
  bucket_start_.push_back(0);
  for (const auto& b : buckets) {
    bucket_triangles_.insert(bucket_triangles_.end(), b.begin(), b.end());
    bucket_start_.push_back(bucket_triangles_.size());
  }
  all_triangles_.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < all_triangles_.size(); ++t) all_triangles_[t] = static_cast<int>(t);
}

int Slicer::bucket(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - bottom_) / bucket_height_)), 0, kBuckets - 1);
}

std::vector<Contour> Slicer::horizontal(double y) {
  const std::size_t b = static_cast<std::size_t>(bucket(y));
  const std::span<const int> triangles(bucket_triangles_.data() + bucket_start_[b],
                                       bucket_start_[b + 1] - bucket_start_[b]);
  for (int t : triangles)
    for (int c : mesh_.triangles[static_cast<std::size_t>(t)])
      distance_[static_cast<std::size_t>(c)] = mesh_.positions[static_cast<std::size_t>(c)].y() - y;
  return slice_triangles(triangles, Vector3d(0, y, 0), Vector3d::UnitX(), Vector3d::UnitZ());
}

std::vector<Contour> Slicer::slice(const Vector3d& origin, const Vector3d& normal,
                                   const Vector3d& u, const Vector3d& v) {
  for (std::size_t i = 0; i < mesh_.positions.size(); ++i)
    distance_[i] = normal.dot(mesh_.positions[i] - origin);
  return slice_triangles(all_triangles_, origin, u, v);
}

// Chains the segments of the given triangles (distance_ set for their
// vertices) into contours; a node already visited ends a chain.
std::vector<Contour> Slicer::slice_triangles(std::span<const int> triangles, const Vector3d& origin,
                                             const Vector3d& u, const Vector3d& v) {
  crossing_.clear();
  points_.clear();
  links_.clear();
  auto node = [&](int a, int b) {
    if (a > b) std::swap(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
    const auto [it, inserted] = crossing_.try_emplace(key, static_cast<int>(points_.size()));
    if (inserted) {
      const double da = distance_[static_cast<std::size_t>(a)];
      const double db = distance_[static_cast<std::size_t>(b)];
      const double t = da / (da - db);
      points_.push_back(mesh_.positions[static_cast<std::size_t>(a)] +
                        t * (mesh_.positions[static_cast<std::size_t>(b)] -
                             mesh_.positions[static_cast<std::size_t>(a)]));
      links_.push_back({-1, -1});
    }
    return it->second;
  };
  for (int index : triangles) {
    const auto& t = mesh_.triangles[static_cast<std::size_t>(index)];
    std::array<bool, 3> above{};
    for (std::size_t c = 0; c < 3; ++c) above[c] = distance_[static_cast<std::size_t>(t[c])] >= 0.0;
    if (above[0] == above[1] && above[1] == above[2]) continue;
    std::array<int, 2> ends{};
    int n = 0;
    for (std::size_t c = 0; c < 3; ++c)
      if (above[c] != above[(c + 1) % 3])
        ends[static_cast<std::size_t>(n++)] = node(t[c], t[(c + 1) % 3]);
    link(ends[0], ends[1]);
    link(ends[1], ends[0]);
  }
  std::vector<char> visited(points_.size(), 0);
  std::vector<Contour> contours;
  for (std::size_t start = 0; start < points_.size(); ++start) {
    if (visited[start]) continue;
    Contour contour;
    int previous = -1, current = static_cast<int>(start);
    while (current >= 0 && !visited[static_cast<std::size_t>(current)]) {
      visited[static_cast<std::size_t>(current)] = 1;
      contour.points3.push_back(points_[static_cast<std::size_t>(current)]);
      const auto& l = links_[static_cast<std::size_t>(current)];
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

void Slicer::link(int a, int b) {
  auto& l = links_[static_cast<std::size_t>(a)];
  (l[0] < 0 ? l[0] : l[1]) = b;
}

Vector3d contour_point_towards(const Contour& c, const Vector2d& from, const Vector2d& direction,
                               const Vector3d& origin, const Vector3d& u, const Vector3d& v) {
  const Vector2d normal(-direction.y(), direction.x());
  double best = -1;
  Vector2d hit = from;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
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

BodyScan::BodyScan(const TriangleMesh& body) : body_(body), slicer_(body) {
  const Eigen::AlignedBox3d box = mesh_bounds(body);
  bottom_ = box.min().y();
  height_ = box.sizes().y();
  centre_x_ = box.center().x();
  centre_z_ = box.center().z();
  double largest = 0;
  for (const Contour& c : slicer_.horizontal(bottom_ + 0.55 * height_)) {
    if (c.area > largest) {
      largest = c.area;
      centre_x_ = c.centroid.x();
      centre_z_ = c.centroid.y();
    }
  }
}

int BodyScan::level_of(double y) const {
  return static_cast<int>(std::lround((y - bottom_) / height_ * kLevels));
}

int BodyScan::level_above(double y) const {
  return static_cast<int>(std::ceil((y - bottom_) / height_ * kLevels - 1e-9));
}

const std::optional<Contour>& BodyScan::torso_at_level(int k) {
  const auto found = torso_levels_.find(k);
  if (found != torso_levels_.end()) return found->second;
  return torso_levels_.emplace(k, torso(level_y(k))).first->second;
}

int BodyScan::level_at_fraction(double f) const {
  return static_cast<int>(std::lround(f * kLevels));
}

std::vector<Contour> BodyScan::across(const Vector3d& origin, const Vector3d& normal, Vector3d& u,
                                      Vector3d& v) {
  u = normal.cross(Vector3d::UnitZ());
  if (u.norm() < 1e-6) u = normal.cross(Vector3d::UnitX());
  u.normalize();
  v = normal.cross(u).normalized();
  return slicer_.slice(origin, normal, u, v);
}

std::optional<Contour> BodyScan::torso(double y) {
  std::optional<Contour> best;
  for (Contour& c : at(y))
    if (c.min_u < centre_x_ && c.max_u > centre_x_ && (!best || c.area > best->area))
      best = std::move(c);
  return best;
}

std::optional<Contour> BodyScan::leg(double y, int side) {
  std::optional<Contour> best;
  for (Contour& c : at(y)) {
    if (c.min_u < centre_x_ && c.max_u > centre_x_) continue;
    if (side * (c.centroid.x() - centre_x_) <= 0 || c.area < 4e-4) continue;
    if (!best || std::abs(c.centroid.x() - centre_x_) < std::abs(best->centroid.x() - centre_x_))
      best = std::move(c);
  }
  return best;
}

double BodyScan::reach(const Contour& contour, int side, Vector2d* where) const {
  double best = -std::numeric_limits<double>::max();
  for (const Vector2d& p : contour.points)
    if (side * (p.x() - centre_x_) > best) {
      best = side * (p.x() - centre_x_);
      if (where) *where = p;
    }
  return best;
}

}  // namespace toile
