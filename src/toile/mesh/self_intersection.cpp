#include "toile/mesh/self_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace toile {
namespace {

using Eigen::Vector3d;
using Triangle = std::array<int, 3>;

// The sign of the volume of the tetrahedron (a, b, c, d): which side of the
// plane through a, b and c the point d is on. Its rounding error is bounded
// by a multiple of the product of the edge lengths; a volume within that
// bound is taken as 0 (touching), so a near-contact is never counted as a
// crossing by chance.
int orientation(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  const Vector3d ab = b - a, ac = c - a, ad = d - a;
  const double volume = ab.cross(ac).dot(ad);
  const double bound = 1e-12 * ab.norm() * ac.norm() * ad.norm();
  return volume > bound ? 1 : volume < -bound ? -1 : 0;
}

// Whether the segment pq pierces triangle abc strictly: p and q strictly on
// either side of its plane, and the line pq strictly inside its three edges.
bool pierces(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
             const Vector3d& c) {
  const int sp = orientation(a, b, c, p), sq = orientation(a, b, c, q);
  if (sp == 0 || sq == 0 || sp == sq) return false;
  const int e0 = orientation(p, q, a, b), e1 = orientation(p, q, b, c),
            e2 = orientation(p, q, c, a);
  return e0 != 0 && e0 == e1 && e1 == e2;
}

int shared_vertices(const Triangle& s, const Triangle& t) {
  int shared = 0;
  for (int a : s) shared += static_cast<int>(a == t[0] || a == t[1] || a == t[2]);
  return shared;
}

// Whether an edge of `e` pierces triangle `f`: every edge, or only the one
// opposite `e`'s corner `skip` (0-2) when that corner is also `f`'s.
bool edge_pierces(const TriangleMesh& mesh, const Triangle& e, const Triangle& f, int skip) {
  const auto x = [&](int v) -> const Vector3d& {
    return mesh.positions[static_cast<std::size_t>(v)];
  };
  for (int k = 0; k < 3; ++k) {
    if (skip >= 0 && k != (skip + 1) % 3) continue;
    if (pierces(x(e[static_cast<std::size_t>(k)]), x(e[static_cast<std::size_t>((k + 1) % 3)]),
                x(f[0]), x(f[1]), x(f[2])))
      return true;
  }
  return false;
}

// Triangles that share no vertex cross when an edge of either pierces the
// other. Triangles that share one vertex v cross beyond it when the edge of
// either opposite v pierces the other: the line where their planes meet
// runs from v into both and leaves one of them first, through its opposite
// edge, inside the other (the edges at v meet the other only at v).
// Triangles that share an edge cannot cross.
bool crosses(const TriangleMesh& mesh, const Triangle& s, const Triangle& t) {
  switch (shared_vertices(s, t)) {
    case 0:
      return edge_pierces(mesh, s, t, -1) || edge_pierces(mesh, t, s, -1);
    case 1:
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          if (s[static_cast<std::size_t>(i)] == t[static_cast<std::size_t>(j)])
            return edge_pierces(mesh, s, t, i) || edge_pierces(mesh, t, s, j);
        }
      }
      return false;
    default:
      return false;
  }
}

// The broad phase: every triangle's box, in a grid of cubic cells about
// twice the mean edge long. A pair of boxes that overlap is looked at once,
// in the cell that holds the lowest corner of their overlap.
struct Grid {
  double cell = 1.0;
  Vector3d origin = Vector3d::Zero();

  std::array<std::int64_t, 3> cell_of(const Vector3d& p) const {
    return {static_cast<std::int64_t>(std::floor((p.x() - origin.x()) / cell)),
            static_cast<std::int64_t>(std::floor((p.y() - origin.y()) / cell)),
            static_cast<std::int64_t>(std::floor((p.z() - origin.z()) / cell))};
  }
};

std::uint64_t cell_key(const std::array<std::int64_t, 3>& c) {
  // 21 bits a coordinate: cells are counted from the mesh's lowest corner.
  return (static_cast<std::uint64_t>(c[0]) << 42) | (static_cast<std::uint64_t>(c[1]) << 21) |
         static_cast<std::uint64_t>(c[2]);
}

Grid grid_for(const TriangleMesh& mesh, const std::vector<Eigen::AlignedBox3d>& boxes) {
  const Eigen::AlignedBox3d bounds = mesh_bounds(mesh);
  Grid g;
  g.origin = bounds.min();
  double edges = 0.0;
  for (const Eigen::AlignedBox3d& b : boxes) edges += b.diagonal().norm();
  g.cell = std::max(2.0 * edges / static_cast<double>(std::max<std::size_t>(boxes.size(), 1)),
                    // At most 2^21 cells a side.
                    bounds.diagonal().maxCoeff() / 1e6);
  if (!(g.cell > 0.0)) g.cell = 1.0;
  return g;
}

}  // namespace

std::vector<std::array<int, 2>> self_intersecting_pairs(const TriangleMesh& mesh) {
  std::vector<Eigen::AlignedBox3d> boxes;
  boxes.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    Eigen::AlignedBox3d b;
    for (int v : t) b.extend(mesh.positions[static_cast<std::size_t>(v)]);
    boxes.push_back(b);
  }
  const Grid grid = grid_for(mesh, boxes);
  std::unordered_map<std::uint64_t, std::vector<int>> cells;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!boxes[i].min().allFinite() || !boxes[i].max().allFinite()) continue;
    const auto lo = grid.cell_of(boxes[i].min()), hi = grid.cell_of(boxes[i].max());
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
          cells[cell_key({x, y, z})].push_back(static_cast<int>(i));
  }
  std::vector<std::array<int, 2>> pairs;
  for (const auto& [key, members] : cells) {
    for (std::size_t m = 0; m < members.size(); ++m) {
      for (std::size_t n = m + 1; n < members.size(); ++n) {
        const int i = std::min(members[m], members[n]), j = std::max(members[m], members[n]);
        const Eigen::AlignedBox3d& a = boxes[static_cast<std::size_t>(i)];
        const Eigen::AlignedBox3d& b = boxes[static_cast<std::size_t>(j)];
        if (!a.intersects(b)) continue;
        if (cell_key(grid.cell_of(a.min().cwiseMax(b.min()))) != key) continue;
        const Triangle& s = mesh.triangles[static_cast<std::size_t>(i)];
        const Triangle& t = mesh.triangles[static_cast<std::size_t>(j)];
        if (crosses(mesh, s, t)) pairs.push_back({i, j});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace toile
