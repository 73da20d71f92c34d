#include "toile/avatar/isosurface.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "toile/disjoint_sets.hpp"

namespace toile {
namespace {

// Builds the triangles cell by cell, one vertex per sign-changing grid edge.
class TetrahedraPolygonizer {
 public:
  explicit TetrahedraPolygonizer(const ScalarGrid& grid) : grid_(grid) {
    vertex_of_edge_.reserve(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny) * 8);
  }

  TriangleMesh run() {
    for (int k = 0; k + 1 < grid_.nz; ++k)
      for (int j = 0; j + 1 < grid_.ny; ++j)
        for (int i = 0; i + 1 < grid_.nx; ++i) cell(i, j, k);
    return std::move(mesh_);
  }

 private:
  // Corner c of a cell is the bit set (x = 1, y = 2, z = 4) of its offsets.
  void cell(int i, int j, int k) {
    std::array<float, 8> f{};
    bool any_inside = false, any_outside = false;
    for (int c = 0; c < 8; ++c) {
      f[static_cast<size_t>(c)] = grid_.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      (f[static_cast<size_t>(c)] < 0.0f ? any_inside : any_outside) = true;
    }
    if (!any_inside || !any_outside) return;
    // Kuhn's six tetrahedra: the monotone paths 0 → 7 adding one axis at a
    // time; the path's permutation parity is the tetrahedron's orientation.
    static constexpr std::array<std::array<int, 3>, 6> kAxisOrders = {
        {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
    for (size_t p = 0; p < kAxisOrders.size(); ++p) {
      const auto& order = kAxisOrders[p];
      std::array<int, 4> tet = {0, 1 << order[0], (1 << order[0]) | (1 << order[1]), 7};
      if (p >= 3) std::swap(tet[2], tet[3]);  // odd permutation: restore positive orientation
      tetrahedron(i, j, k, tet, f);
    }
  }

  // tet: four cell corners, positively oriented. Emits the zero set with the
  // positive (outside) side in front.
  void tetrahedron(int i, int j, int k, std::array<int, 4> tet, const std::array<float, 8>& f) {
    std::array<bool, 4> inside{};
    int inside_count = 0;
    for (size_t n = 0; n < 4; ++n) {
      inside[n] = f[static_cast<size_t>(tet[n])] < 0.0f;
      inside_count += inside[n] ? 1 : 0;
    }
    if (inside_count == 0 || inside_count == 4) return;
    // Reorder as an even permutation (orientation kept) with the lone vertex,
    // or the two inside vertices, first.
    std::array<int, 4> order{};
    if (inside_count == 2) {
      int a = 0, b = 2;
      for (int n = 0; n < 4; ++n)
        order[static_cast<size_t>(inside[static_cast<size_t>(n)] ? a++ : b++)] = n;
    } else {
      const bool lone_state = inside_count == 1;
      int lone = 0;
      while (inside[static_cast<size_t>(lone)] != lone_state) ++lone;
      order[0] = lone;
      int b = 1;
      for (int n = 0; n < 4; ++n)
        if (n != lone) order[static_cast<size_t>(b++)] = n;
    }
    if (odd_permutation(order)) std::swap(order[2], order[3]);
    std::array<int, 4> v{};
    for (size_t n = 0; n < 4; ++n) v[n] = tet[static_cast<size_t>(order[n])];
    auto edge = [&](int a, int b) {
      return vertex_on_edge(i, j, k, v[static_cast<size_t>(a)], v[static_cast<size_t>(b)], f);
    };
    if (inside_count == 1) {
      // Inside vertex v0: (01, 02, 03) faces away from it (derivation in
      // docs/algorithms.md, "Bodies and landmarks").
      add(edge(0, 1), edge(0, 2), edge(0, 3));
    } else if (inside_count == 3) {
      add(edge(0, 1), edge(0, 3), edge(0, 2));  // outside vertex v0: the flip
    } else {
      // Inside v0, v1: the quad 02, 03, 13, 12; split along its shorter diagonal.
      const int q0 = edge(0, 2), q1 = edge(0, 3), q2 = edge(1, 3), q3 = edge(1, 2);
      const auto& P = mesh_.positions;
      if ((P[static_cast<size_t>(q0)] - P[static_cast<size_t>(q2)]).squaredNorm() <=
          (P[static_cast<size_t>(q1)] - P[static_cast<size_t>(q3)]).squaredNorm()) {
        add(q0, q1, q2);
        add(q0, q2, q3);
      } else {
        add(q0, q1, q3);
        add(q1, q2, q3);
      }
    }
  }

  static bool odd_permutation(const std::array<int, 4>& p) {
    int inversions = 0;
    for (size_t a = 0; a < 4; ++a)
      for (size_t b = a + 1; b < 4; ++b) inversions += p[a] > p[b] ? 1 : 0;
    return (inversions & 1) != 0;
  }

  void add(int a, int b, int c) {
    if (a == b || b == c || a == c) return;  // cannot happen: distinct edges get distinct vertices
    mesh_.triangles.push_back({a, b, c});
  }

  // Kuhn edges join corners a ⊂ b (as bit sets); the key is the grid vertex
  // at the smaller corner and the edge's direction bits.
  int vertex_on_edge(int i, int j, int k, int a, int b, const std::array<float, 8>& f) {
    if ((a & b) != a) std::swap(a, b);
    const int gi = i + (a & 1), gj = j + ((a >> 1) & 1), gk = k + ((a >> 2) & 1);
    const uint64_t base = static_cast<uint64_t>(gi) +
                          static_cast<uint64_t>(grid_.nx) *
                              (static_cast<uint64_t>(gj) +
                               static_cast<uint64_t>(grid_.ny) * static_cast<uint64_t>(gk));
    const uint64_t key = base * 8 + static_cast<uint64_t>(a ^ b);
    const auto [it, inserted] = vertex_of_edge_.try_emplace(key, mesh_.vertex_count());
    if (inserted) {
      const double fa = f[static_cast<size_t>(a)], fb = f[static_cast<size_t>(b)];
      const double t = fa / (fa - fb);
      const Eigen::Vector3d pa = grid_.origin + grid_.cell * Eigen::Vector3d(gi, gj, gk);
      const Eigen::Vector3d d(((a ^ b) & 1), (((a ^ b) >> 1) & 1), (((a ^ b) >> 2) & 1));
      mesh_.positions.push_back(pa + t * grid_.cell * d);
    }
    return it->second;
  }

  const ScalarGrid& grid_;
  TriangleMesh mesh_;
  std::unordered_map<uint64_t, int> vertex_of_edge_;
};

}  // namespace

TriangleMesh polygonize(const ScalarGrid& grid) {
  return TetrahedraPolygonizer(grid).run();
}

void keep_largest_component(TriangleMesh& mesh) {
  const size_t n = mesh.positions.size();
  DisjointSets components(static_cast<int>(n));
  for (const auto& t : mesh.triangles)
    for (int c = 1; c < 3; ++c) components.join(t[0], t[static_cast<size_t>(c)]);
  std::vector<int> triangles_of_root(n, 0);
  for (const auto& t : mesh.triangles)
    ++triangles_of_root[static_cast<size_t>(components.find(t[0]))];
  const int largest =
      static_cast<int>(std::max_element(triangles_of_root.begin(), triangles_of_root.end()) -
                       triangles_of_root.begin());
  std::vector<int> new_index(n, -1);
  TriangleMesh kept;
  for (const auto& t : mesh.triangles) {
    if (components.find(t[0]) != largest) continue;
    std::array<int, 3> r{};
    for (size_t c = 0; c < 3; ++c) {
      int& index = new_index[static_cast<size_t>(t[c])];
      if (index < 0) {
        index = kept.vertex_count();
        kept.positions.push_back(mesh.positions[static_cast<size_t>(t[c])]);
      }
      r[c] = index;
    }
    kept.triangles.push_back(r);
  }
  mesh = std::move(kept);
}

void taubin_smooth(TriangleMesh& mesh, int iterations, double lambda, double mu) {
  const size_t n = mesh.positions.size();
  // Neighbours in compressed rows: every edge once per direction.
  std::vector<std::pair<int, int>> edges;
  edges.reserve(mesh.triangles.size() * 6);
  for (const auto& t : mesh.triangles)
    for (size_t c = 0; c < 3; ++c) {
      edges.emplace_back(t[c], t[(c + 1) % 3]);
      edges.emplace_back(t[(c + 1) % 3], t[c]);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<size_t> row(n + 1, 0);
  for (const auto& e : edges) ++row[static_cast<size_t>(e.first) + 1];
  std::partial_sum(row.begin(), row.end(), row.begin());

  std::vector<Eigen::Vector3d> next(n);
  auto step = [&](double factor) {
    for (size_t v = 0; v < n; ++v) {
      const size_t begin = row[v], end = row[v + 1];
      if (begin == end) {
        next[v] = mesh.positions[v];
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (size_t e = begin; e < end; ++e)
        mean += mesh.positions[static_cast<size_t>(edges[e].second)];
      mean /= static_cast<double>(end - begin);
      next[v] = mesh.positions[v] + factor * (mean - mesh.positions[v]);
    }
    mesh.positions.swap(next);
  };
  for (int it = 0; it < iterations; ++it) {
    step(lambda);
    step(mu);
  }
}

}  // namespace toile
