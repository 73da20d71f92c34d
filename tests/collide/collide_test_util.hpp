#pragma once
// Closed test meshes for the collider tests: an axis-aligned box, an
// icosphere, and a minimal OBJ reader (v/f lines, metres) for the real body.

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile::test {

/// The box [lo, hi], 12 triangles, outward winding.
inline TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.positions.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                i & 4 ? hi.z() : lo.z());
  }
  // Each face's corners counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

/// An icosahedron subdivided `levels` times, vertices on the sphere of
/// `radius` (m) about `center`, outward winding.
inline TriangleMesh icosphere(int levels, double radius,
                              const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> mid;
    const auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int index = static_cast<int>(v.size()) - 1;
      mid.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  TriangleMesh mesh;
  for (const auto& p : v) mesh.positions.push_back(center + radius * p);
  mesh.triangles = f;
  return mesh;
}

/// Reads the `v` and `f` lines of an OBJ file (polygons split into fans);
/// nothing when the file cannot be opened.
inline std::optional<TriangleMesh> read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  TriangleMesh mesh;
  std::string line;
  while (std::getline(in, line)) {
    const char* c = line.c_str();
    char* end = nullptr;
    if (line.rfind("v ", 0) == 0) {
      Eigen::Vector3d p;
      c += 2;
      for (int k = 0; k < 3; ++k, c = end) p[k] = std::strtod(c, &end);
      mesh.positions.push_back(p);
    } else if (line.rfind("f ", 0) == 0) {
      std::vector<int> corners;
      c += 2;
      for (;;) {
        const long index = std::strtol(c, &end, 10);
        if (end == c) break;
        corners.push_back(static_cast<int>(index) - 1);
        c = end;
        while (*c != '\0' && *c != ' ' && *c != '\t') ++c;  // skip /vt/vn
      }
      for (std::size_t k = 2; k < corners.size(); ++k) {
        mesh.triangles.push_back({corners[0], corners[k - 1], corners[k]});
      }
    }
  }
  return mesh;
}

}  // namespace toile::test
