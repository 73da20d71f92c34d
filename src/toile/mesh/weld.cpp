#include "toile/mesh/weld.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace toile {
namespace {

struct Cell {
  std::int64_t x, y, z;
  bool operator==(const Cell&) const = default;
};

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    // Large primes (Teschner et al. 2003, "Optimized spatial hashing for
    // collision detection of deformable objects") spread nearby cells.
    const auto h = (static_cast<std::uint64_t>(c.x) * 73856093ULL) ^
                   (static_cast<std::uint64_t>(c.y) * 19349663ULL) ^
                   (static_cast<std::uint64_t>(c.z) * 83492791ULL);
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

double weld_tolerance(const Eigen::AlignedBox3d& bounds) {
  return bounds.isEmpty() ? 0.0 : 1e-9 * bounds.diagonal().norm();
}

Welding weld_by_position(std::span<const Eigen::Vector3d> positions, double tolerance) {
  // A zero tolerance (every position at one place) still needs a cell size;
  // the distance test below then asks for exact equality.
  const double cell_size = tolerance > 0.0 ? tolerance : 1.0;
  // Clamped so that a far-out point (1e34 at a 1e-9 tolerance) still has a
  // cell rather than an out-of-range conversion; such points share the edge
  // cells, where the distance test below still tells them apart.
  const auto index = [&](double v) {
    constexpr double kLimit = 4e18;  // within int64
    return static_cast<std::int64_t>(std::clamp(std::floor(v / cell_size), -kLimit, kLimit));
  };
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    return Cell{index(p.x()), index(p.y()), index(p.z())};
  };
  std::unordered_map<Cell, std::vector<int>, CellHash> grid;  // cell → welded vertices
  grid.reserve(positions.size());
  std::vector<const Eigen::Vector3d*> place;  // welded vertex → its first position
  Welding welding;
  welding.vertex_of.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Eigen::Vector3d& p = positions[i];
    const Cell c = cell_of(p);
    int found = -1;
    for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
        for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (int v : it->second) {
            if ((*place[static_cast<std::size_t>(v)] - p).norm() <= tolerance) {
              found = v;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = welding.vertex_count++;
      place.push_back(&p);
      grid[c].push_back(found);
    }
    welding.vertex_of[i] = found;
  }
  return welding;
}

}  // namespace toile
