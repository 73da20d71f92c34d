#pragma once
// Indexed triangle meshes: bodies, and the draped garment on its way out.
// Positions in metres, y up, right-handed (docs/architecture.md, conventions); triangles
// counter-clockwise seen from outside.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace toile {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> positions;     ///< m
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  std::vector<Eigen::Vector3d> normals;       ///< empty, or one unit normal per vertex
  std::vector<Eigen::Vector2d> uvs;           ///< empty, or one texture coordinate per vertex

  int vertex_count() const { return static_cast<int>(positions.size()); }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

/// The axis-aligned box around every vertex (empty for a mesh without any).
Eigen::AlignedBox3d mesh_bounds(const TriangleMesh& mesh);

/// Adds `mesh`'s vertices and triangles to `to` (its triangles renumbered
/// after `to`'s vertices; positions only: normals and uvs are not carried).
void append_mesh(TriangleMesh& to, const TriangleMesh& mesh);

/// Every triangle's edges as (key, 3 · triangle + k), edge k running from
/// corner k to corner k + 1, sorted by key (min · 2³² + max of its two
/// vertices): an edge's triangles lie together.
std::vector<std::pair<std::int64_t, int>> sorted_edges(const TriangleMesh& mesh);

/// The unit normal of each vertex: the mean of its triangles' normals
/// weighted by the triangles' corner angles there (Thürmer & Wüthrich 1998,
/// "Computing vertex normals from polygonal meshes"), which does not depend
/// on how the surface around a vertex is split into triangles. A vertex in
/// no triangle of positive area gets (0, 1, 0).
std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& mesh);

/// Throws InputError naming `what` unless every position (and uv, normal) is
/// finite, normals and uvs are empty or one per vertex, and every triangle
/// has three distinct vertex indices in range.
void validate_mesh(const TriangleMesh& mesh, const std::string& what);

}  // namespace toile
