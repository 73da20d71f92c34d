// check_mesh and mesh_warnings (mesh_io.hpp): the edge-incidence counts of a
// welded triangle soup and the winding's sign from the enclosed volume.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "toile/disjoint_sets.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/mesh/weld.hpp"

namespace toile {
namespace {

std::string with_count(int n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

}  // namespace

MeshCheck check_mesh(const TriangleMesh& mesh) {
  MeshCheck check;
  const Eigen::AlignedBox3d bounds = mesh_bounds(mesh);
  const Welding welding = weld_by_position(mesh.positions, weld_tolerance(bounds));

  // Each triangle's directed edges, keyed by the welded endpoints (smaller
  // first) and marked by the direction the triangle runs along it. Sorting
  // brings the uses of one edge together.
  struct EdgeUse {
    std::uint64_t key;
    bool forward;  // the triangle runs from the smaller vertex to the larger
    bool operator<(const EdgeUse& o) const { return key < o.key; }
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.triangles.size() * 3);
  DisjointSets pieces(welding.vertex_count);
  std::vector<bool> in_triangle(static_cast<std::size_t>(welding.vertex_count), false);
  const Eigen::Vector3d centre = bounds.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                                  : Eigen::Vector3d(bounds.center());
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    // The volume is taken from the triangles as they are, welded or not:
    // coincident vertices give the same sum.
    const Eigen::Vector3d p0 = mesh.positions[static_cast<std::size_t>(t[0])] - centre;
    const Eigen::Vector3d p1 = mesh.positions[static_cast<std::size_t>(t[1])] - centre;
    const Eigen::Vector3d p2 = mesh.positions[static_cast<std::size_t>(t[2])] - centre;
    six_volume += p0.dot(p1.cross(p2));

    std::array<int, 3> w{};
    for (int k = 0; k < 3; ++k) w[k] = welding.vertex_of[static_cast<std::size_t>(t[k])];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = w[k], b = w[(k + 1) % 3];
      const auto lo = static_cast<std::uint64_t>(std::min(a, b));
      const auto hi = static_cast<std::uint64_t>(std::max(a, b));
      uses.push_back({lo << 32 | hi, a < b});
      pieces.join(a, b);
      in_triangle[static_cast<std::size_t>(a)] = true;
    }
  }
  check.signed_volume_m3 = six_volume / 6.0;

  std::sort(uses.begin(), uses.end());
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const std::size_t n = j - i;
    if (n == 1) {
      ++check.boundary_edges;
    } else if (n == 2) {
      // Consistently wound neighbours run along their shared edge in
      // opposite directions.
      if (uses[i].forward == uses[i + 1].forward) ++check.inconsistent_edges;
    } else {
      ++check.non_manifold_edges;
    }
    i = j;
  }
  for (int v = 0; v < welding.vertex_count; ++v) {
    if (in_triangle[static_cast<std::size_t>(v)] && pieces.find(v) == v) ++check.components;
  }
  return check;
}

std::vector<std::string> mesh_warnings(const MeshCheck& check) {
  std::vector<std::string> warnings;
  if (check.boundary_edges > 0) {
    warnings.push_back(with_count(check.boundary_edges, "boundary edge", "boundary edges") +
                       ": the surface has holes");
  }
  if (check.non_manifold_edges > 0) {
    warnings.push_back(
        with_count(check.non_manifold_edges, "non-manifold edge", "non-manifold edges") +
        ": three or more triangles meet there");
  }
  if (check.inconsistent_edges > 0) {
    warnings.push_back(
        with_count(check.inconsistent_edges, "inconsistent edge", "inconsistent edges") +
        ": neighbouring triangles are wound opposite ways (some normals are flipped)");
  }
  if (check.components > 1) {
    warnings.push_back(with_count(check.components, "piece", "separate pieces") +
                       ": the mesh is not one connected surface");
  }
  if (check.components == 0) warnings.push_back("the mesh has no triangles");
  if (check.signed_volume_m3 < 0.0) {
    std::ostringstream volume;
    volume.precision(3);
    volume << check.signed_volume_m3;
    warnings.push_back("negative volume (" + volume.str() +
                       " m³): the triangles are wound inward (normals point in)");
  }
  return warnings;
}

}  // namespace toile
