#pragma once
// Small meshes and files for the mesh/ tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "toile/mesh/triangle_mesh.hpp"

namespace toile::testing {

/// Whether one of `warnings` mentions `text`.
inline bool has_warning(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

/// The box [0, size.x] × [0, size.y] × [0, size.z]: 8 vertices (vertex i
/// has x = bit 0, y = bit 1, z = bit 2 of i), 12 triangles oriented outward
/// by the sign of their normal against the direction from the centre, which
/// does not rely on the code under test.
inline TriangleMesh box(const Eigen::Vector3d& size) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.positions.emplace_back((i & 1) * size.x(), ((i >> 1) & 1) * size.y(),
                             ((i >> 2) & 1) * size.z());
  }
  // The two corners of each face that differ in the face's other two bits.
  for (int axis = 0; axis < 3; ++axis) {
    const int a = 1 << ((axis + 1) % 3), b = 1 << ((axis + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side << axis;
      const std::array<std::array<int, 3>, 2> quad{
          {{base, base + a, base + a + b}, {base, base + a + b, base + b}}};
      for (auto t : quad) {
        const Eigen::Vector3d n =
            (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
        const Eigen::Vector3d out = m.positions[t[0]] - size / 2;
        if (n.dot(out) < 0) std::swap(t[1], t[2]);
        m.triangles.push_back(t);
      }
    }
  }
  return m;
}

/// A flat open grid of (n+1)² vertices in the plane y = height, with uvs.
inline TriangleMesh grid(int n, double size, double height) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      m.positions.emplace_back(u * size, height, -v * size);
      m.uvs.emplace_back(u, v);
      m.normals.emplace_back(0, 1, 0);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.push_back({a, b, c});  // counter-clockwise seen from +y
      m.triangles.push_back({a, c, d});
    }
  }
  return m;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << file;
}

}  // namespace toile::testing
