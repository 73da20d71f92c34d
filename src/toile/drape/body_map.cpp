#include "toile/drape/body_map.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "toile/error.hpp"

namespace toile {
namespace {

// A landmark's point, or the middle of a left/right pair's.
std::optional<Eigen::Vector3d> point_of(const Landmarks& l, const std::string& name) {
  if (const auto p = l.points.find(name); p != l.points.end()) return p->second;
  const auto left = l.points.find(name + "_left"), right = l.points.find(name + "_right");
  if (left == l.points.end() || right == l.points.end()) return std::nullopt;
  return 0.5 * (left->second + right->second);
}

// Interpolates linearly between the entries of `rows`, ordered by `key`,
// clamped at the ends.
template <class Row, class Key, class Blend>
Row interpolate(const std::vector<Row>& rows, double x, Key key, Blend blend) {
  if (x <= key(rows.front())) return rows.front();
  if (x >= key(rows.back())) return rows.back();
  std::size_t k = 1;
  while (key(rows[k]) < x) ++k;
  const double t = (x - key(rows[k - 1])) / (key(rows[k]) - key(rows[k - 1]));
  return blend(rows[k - 1], rows[k], t);
}

}  // namespace

BodyMap::BodyMap(const Landmarks& from, const Landmarks& to)
    : from_skeleton_(body_skeleton(from)), to_skeleton_(body_skeleton(to)) {
  for (const char* name : {"ankle", "knee", "crotch", "hips", "waist", "underbust", "bust",
                           "armpit", "shoulder", "neck"}) {
    const auto a = point_of(from, name), b = point_of(to, name);
    if (!a || !b) continue;
    if (!levels_.empty() && (a->y() <= levels_.back().from_y || b->y() <= levels_.back().to_y))
      continue;  // out of order on one body: the levels must rise on both
    levels_.push_back({a->y(), b->y()});
  }
  if (levels_.size() < 2)
    throw InputError(
        "carrying a placement between bodies: fewer than two landmark levels rise "
        "on both bodies");
  for (const char* name : {"hips", "waist", "underbust", "bust"}) {
    const std::string n = name;
    bool complete = true;
    for (const char* part : {"", "_left", "_right", "_front", "_back"})
      complete = complete && from.points.contains(n + part) && to.points.contains(n + part);
    if (!complete) continue;
    const auto centre = [&](const Landmarks& l) {
      const Eigen::Vector3d& c = l.at(n);
      return Eigen::Vector2d(c.x(), c.z());
    };
    const auto extent = [&](const Landmarks& l) {
      const Eigen::Vector3d& c = l.at(n);
      return Eigen::Vector3d(l.at(n + "_left").x() - l.at(n + "_right").x(),
                             l.at(n + "_front").z() - c.z(), c.z() - l.at(n + "_back").z());
    };
    const Eigen::Vector3d a = extent(from), b = extent(to);
    if (!(a.minCoeff() > 0 && b.minCoeff() > 0)) continue;
    Section s{from.at(n).y(), to.at(n).y(), centre(from), centre(to)};
    s.width = b.x() / a.x();
    s.front = b.y() / a.y();
    s.back = b.z() / a.z();
    if (!sections_.empty() && s.from_y <= sections_.back().from_y) continue;
    sections_.push_back(s);
  }
  if (sections_.empty()) {  // no measured section: centres on the torso chains, no scaling
    const Eigen::Vector3d& a = from_skeleton_.chain(BodyPart::kTorso).joints.front();
    const Eigen::Vector3d& b = to_skeleton_.chain(BodyPart::kTorso).joints.front();
    sections_.push_back({a.y(), b.y(), {a.x(), a.z()}, {b.x(), b.z()}});
  }
}

// Piecewise linear through the levels; beyond the ends, on with the
// nearest segment's slope.
double BodyMap::height_on_to(double y) const {
  std::size_t k = 1;
  while (k + 1 < levels_.size() && levels_[k].from_y < y) ++k;
  const Level& a = levels_[k - 1];
  const Level& b = levels_[k];
  return a.to_y + (y - a.from_y) * (b.to_y - a.to_y) / (b.from_y - a.from_y);
}

BodyMap::Section BodyMap::section_at(double y) const {
  return interpolate(
      sections_, y, [](const Section& s) { return s.from_y; },
      [](const Section& a, const Section& b, double t) {
        Section s;
        s.from_y = a.from_y + t * (b.from_y - a.from_y);
        s.to_y = a.to_y + t * (b.to_y - a.to_y);
        s.from_centre = a.from_centre + t * (b.from_centre - a.from_centre);
        s.to_centre = a.to_centre + t * (b.to_centre - a.to_centre);
        s.width = a.width + t * (b.width - a.width);
        s.front = a.front + t * (b.front - a.front);
        s.back = a.back + t * (b.back - a.back);
        return s;
      });
}

Eigen::Vector3d BodyMap::torso(const Eigen::Vector3d& p) const {
  const Section s = section_at(p.y());
  const double dx = p.x() - s.from_centre.x(), dz = p.z() - s.from_centre.y();
  return {s.to_centre.x() + s.width * dx, height_on_to(p.y()),
          s.to_centre.y() + (dz >= 0 ? s.front : s.back) * dz};
}

Eigen::Matrix3d BodyMap::turn(BodyPart part) const {
  if (part == BodyPart::kTorso || part == BodyPart::kHead) return Eigen::Matrix3d::Identity();
  const auto direction = [&](const BodySkeleton& s) {
    const auto& j = s.chain(part).joints;
    return Eigen::Vector3d(j[1] - j[0]);
  };
  return Eigen::Quaterniond::FromTwoVectors(direction(from_skeleton_), direction(to_skeleton_))
      .toRotationMatrix();
}

Eigen::Vector3d BodyMap::limb(BodyPart part, const Eigen::Vector3d& p) const {
  if (part == BodyPart::kTorso || part == BodyPart::kHead) return torso(p);
  const Eigen::Vector3d& from_root = from_skeleton_.chain(part).joints.front();
  const Eigen::Vector3d& to_root = to_skeleton_.chain(part).joints.front();
  return to_root + turn(part) * (p - from_root);
}

}  // namespace toile
