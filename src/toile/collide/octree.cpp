#include "toile/collide/octree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace toile {

namespace {

// Projections of the triangle's three vertices onto an axis against the
// box's projection radius there: separated if both lie on one side.
bool separated_on(const Eigen::Vector3d& axis, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                  const Eigen::Vector3d& v2, const Eigen::Vector3d& half) {
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r = half.dot(axis.cwiseAbs());
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

}  // namespace

bool triangle_box_overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d center = box.center();
  const Eigen::Vector3d half = 0.5 * box.sizes();
  // Box axes: the triangle's bounding box against the box.
  const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
  for (int k = 0; k < 3; ++k) {
    if (std::min({v0[k], v1[k], v2[k]}) > half[k] || std::max({v0[k], v1[k], v2[k]}) < -half[k]) {
      return false;
    }
  }
  const std::array<Eigen::Vector3d, 3> edges = {v1 - v0, v2 - v1, v0 - v2};
  // The nine edge × box-axis cross products.
  for (const Eigen::Vector3d& e : edges) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k).cross(e);
      if (separated_on(axis, v0, v1, v2, half)) return false;
    }
  }
  // The triangle's plane.
  const Eigen::Vector3d normal = edges[0].cross(edges[1]);
  return std::abs(normal.dot(v0)) <= half.dot(normal.cwiseAbs());
}

Octree::Octree(const TriangleMesh& mesh, const OctreeSettings& settings) : mesh_(&mesh) {
  nodes_.push_back({});
  if (mesh.triangles.empty()) {
    leaf_count_ = 1;
    return;
  }
  root_ = mesh_bounds(mesh);
  // A cube around the mesh, grown a little so that no triangle sits on its
  // boundary by rounding.
  const double edge = root_.sizes().maxCoeff();
  const double pad = 1e-6 * edge + 1e-9;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * edge + pad);
  root_ = Eigen::AlignedBox3d(root_.center() - half, root_.center() + half);

  double edge_sum = 0.0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      edge_sum +=
          (mesh.positions[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])] -
           mesh.positions[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])])
              .norm();
    }
  }
  const double mean_edge = edge_sum / (3.0 * static_cast<double>(mesh.triangles.size()));
  max_depth_ = std::min(settings.max_depth, 10);
  if (max_depth_ <= 0) {
    const double ratio = mean_edge > 0.0 ? root_.sizes().x() / (4.0 * mean_edge) : 1.0;
    max_depth_ = std::clamp(static_cast<int>(std::ceil(std::log2(std::max(ratio, 1.0)))), 1, 10);
  }
  leaf_capacity_ = settings.leaf_capacity > 0 ? settings.leaf_capacity : 8;

  std::vector<int> all(mesh.triangles.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  build(0, root_, all, 0);
}

Eigen::AlignedBox3d Octree::child_box(const Eigen::AlignedBox3d& box, int octant) {
  const Eigen::Vector3d mid = box.center();
  Eigen::Vector3d lo, hi;
  for (int k = 0; k < 3; ++k) {
    const bool upper = (octant >> k) & 1;
    lo[k] = upper ? mid[k] : box.min()[k];
    hi[k] = upper ? box.max()[k] : mid[k];
  }
  return {lo, hi};
}

void Octree::build(int node, const Eigen::AlignedBox3d& box, std::vector<int>& triangles,
                   int level) {
  if (level >= max_depth_ || static_cast<int>(triangles.size()) <= leaf_capacity_) {
    Node& leaf = nodes_[static_cast<std::size_t>(node)];
    leaf.begin = static_cast<int>(leaf_triangles_.size());
    leaf.count = static_cast<int>(triangles.size());
    leaf_triangles_.insert(leaf_triangles_.end(), triangles.begin(), triangles.end());
    depth_ = std::max(depth_, level);
    ++leaf_count_;
    return;
  }
  const int first = static_cast<int>(nodes_.size());
  nodes_[static_cast<std::size_t>(node)].first_child = first;
  nodes_.resize(nodes_.size() + 8);
  // Each child tests its own grown box: a triangle touching a cell face by
  // rounding lands on both sides.
  const double grow = 1e-9 * box.sizes().x();
  std::vector<int> inside;
  inside.reserve(triangles.size());
  for (int octant = 0; octant < 8; ++octant) {
    const Eigen::AlignedBox3d cell = child_box(box, octant);
    Eigen::AlignedBox3d test = cell;
    test.min().array() -= grow;
    test.max().array() += grow;
    inside.clear();
    for (int t : triangles) {
      const auto& tri = mesh_->triangles[static_cast<std::size_t>(t)];
      if (triangle_box_overlap(mesh_->positions[static_cast<std::size_t>(tri[0])],
                               mesh_->positions[static_cast<std::size_t>(tri[1])],
                               mesh_->positions[static_cast<std::size_t>(tri[2])], test)) {
        inside.push_back(t);
      }
    }
    std::vector<int> mine(inside);
    build(first + octant, cell, mine, level + 1);
  }
}

void Octree::query(const Eigen::AlignedBox3d& box, std::vector<int>& out) const {
  if (mesh_->triangles.empty() || !root_.intersects(box)) return;
  const std::size_t start = out.size();
  // Depth-first with an explicit stack: each level leaves at most 7 siblings
  // waiting, and the last split pushes 8 (depth ≤ 10).
  std::array<std::pair<int, Eigen::AlignedBox3d>, 8 * 11> stack;
  int top = 0;
  stack[static_cast<std::size_t>(top++)] = {0, root_};
  while (top > 0) {
    const auto [node, cell] = stack[static_cast<std::size_t>(--top)];
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.first_child < 0) {
      out.insert(out.end(), leaf_triangles_.begin() + n.begin,
                 leaf_triangles_.begin() + n.begin + n.count);
      continue;
    }
    for (int octant = 0; octant < 8; ++octant) {
      const Eigen::AlignedBox3d child = child_box(cell, octant);
      if (child.intersects(box))
        stack[static_cast<std::size_t>(top++)] = {n.first_child + octant, child};
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(start), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(start), out.end()), out.end());
}

double Octree::mean_triangles_per_leaf() const {
  std::int64_t stored = 0, filled = 0;
  for (const Node& n : nodes_) {
    if (n.first_child < 0 && n.count > 0) {
      stored += n.count;
      ++filled;
    }
  }
  return filled > 0 ? static_cast<double>(stored) / static_cast<double>(filled) : 0.0;
}

}  // namespace toile
