#include "toile/mesh/triangle_mesh.hpp"

#include <algorithm>

#include <cmath>

#include "toile/error.hpp"

namespace toile {

void append_mesh(TriangleMesh& to, const TriangleMesh& mesh) {
  const int first = to.vertex_count();
  to.positions.insert(to.positions.end(), mesh.positions.begin(), mesh.positions.end());
  for (const auto& t : mesh.triangles)
    to.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
}

std::vector<std::pair<std::int64_t, int>> sorted_edges(const TriangleMesh& mesh) {
  std::vector<std::pair<std::int64_t, int>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t u = mesh.triangles[t][static_cast<std::size_t>(k)];
      const std::int64_t v = mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace_back(std::min(u, v) * (std::int64_t{1} << 32) + std::max(u, v),
                         static_cast<int>(3 * t) + k);
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

Eigen::AlignedBox3d mesh_bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : mesh.positions) box.extend(p);
  return box;
}

std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.positions[t[1]] - mesh.positions[t[0]])
                                  .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    const double length = n.norm();
    if (!(length > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[k]];
      const Eigen::Vector3d e2 = mesh.positions[t[(k + 2) % 3]] - mesh.positions[t[k]];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      sum[t[k]] += (angle / length) * n;
    }
  }
  for (Eigen::Vector3d& n : sum) {
    const double length = n.norm();
    n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::UnitY();
  }
  return sum;
}

void validate_mesh(const TriangleMesh& mesh, const std::string& what) {
  const auto fail = [&](const std::string& problem) { throw InputError(what + ": " + problem); };
  const std::size_t n = mesh.positions.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!mesh.positions[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
  }
  if (!mesh.normals.empty() && mesh.normals.size() != n) fail("normals are not one per vertex");
  if (!mesh.uvs.empty() && mesh.uvs.size() != n) fail("uvs are not one per vertex");
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    if (!mesh.normals[i].allFinite()) fail("normal " + std::to_string(i) + " is not finite");
  }
  for (std::size_t i = 0; i < mesh.uvs.size(); ++i) {
    if (!mesh.uvs[i].allFinite()) fail("uv " + std::to_string(i) + " is not finite");
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int v : t) {
      if (v < 0 || static_cast<std::size_t>(v) >= n) {
        fail("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) + " of " +
             std::to_string(n));
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      fail("triangle " + std::to_string(i) + " repeats a vertex");
    }
  }
}

}  // namespace toile
