#include "toile/pattern/cloth_nodes.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace toile {
namespace {

/// Passes of settle_cloth_nodes (one or two suffice for the samples; a cap
/// for any file).
constexpr int kSettlePasses = 8;

// The same grid nodes at the same places, to 1e-9 cm (an offset from a grid
// point can move a place's last bits).
bool same_places(const GridNodes& a, const GridNodes& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.first == y.first && (x.second.position - y.second.position).norm() <= 1e-9;
  });
}

std::array<int, 2> lowest_index(const GridNodes& nodes) {
  std::array<int, 2> low{INT_MAX, INT_MAX};
  for (const auto& [key, node] : nodes) {
    low = {std::min(low[0], key.first), std::min(low[1], key.second)};
  }
  return nodes.empty() ? std::array<int, 2>{0, 0} : low;
}

}  // namespace

double outline_param_at(const std::vector<Vec2>& outline, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity(), param = 0, along = 0;
  for (std::size_t k = 0; k < outline.size(); ++k) {
    const Vec2& a = outline[k];
    const Vec2 ab = outline[(k + 1) % outline.size()] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - p).squaredNorm();
    if (d < best) {
      best = d;
      param = along + t * std::sqrt(len2);
    }
    along += std::sqrt(len2);
  }
  return param;
}

GridNodes nodes_of_mesh(const PieceMesh& mesh) {
  GridNodes nodes;
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    nodes[{mesh.grid[k][0], mesh.grid[k][1]}] = {mesh.positions[k], mesh.dz_cm[k],
                                                 mesh.outline_param[k], false};
  }
  return nodes;
}

GridNodes stored_nodes(const GridNodes& nodes, double h) {
  const auto [i0, j0] = lowest_index(nodes);
  GridNodes out;
  for (const auto& [key, node] : nodes) {
    const Vec2 offset = node.position - Vec2(key.first * h, key.second * h);
    const int x = key.first - i0, y = key.second - j0;
    GridNode stored = node;
    stored.position = Vec2(x * h, y * h) + offset;
    out[{x, y}] = stored;
  }
  return out;
}

SettledNodes settle_cloth_nodes(const GridNodes& start, double h) {
  SettledNodes s;
  s.origin = lowest_index(start);
  s.nodes = stored_nodes(start, h);
  const auto read_back = [&] {
    s.read_back = build_piece_mesh(s.nodes, h);
    s.outline.clear();
    for (int particle : s.read_back.boundary) {
      s.outline.push_back(s.read_back.positions[static_cast<std::size_t>(particle)]);
    }
  };
  for (int pass = 0; pass < kSettlePasses; ++pass) {
    read_back();
    if (s.outline.size() < 3) break;
    Piece loop;
    loop.outline = s.outline;
    s.mesh = discretize_piece(loop, h);
    const GridNodes again = nodes_of_mesh(s.mesh);
    if (again.empty()) break;
    if (same_places(again, s.nodes)) return s;
    // A node beyond the lowest index shifts the stored frame.
    const auto [di, dj] = lowest_index(again);
    s.origin = {s.origin[0] + di, s.origin[1] + dj};
    s.nodes = stored_nodes(again, h);
  }
  // Not settled (or nothing to settle): the nodes as they are.
  read_back();
  s.mesh = s.read_back;
  return s;
}

}  // namespace toile
