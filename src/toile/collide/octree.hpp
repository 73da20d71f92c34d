#pragma once
// The octree over the body's triangles (docs/paper.md §4.1: "the body's
// triangles are divided by an octree; each cell checks only the point–face
// pairs in it"). The root is the cube around the mesh; a cell holding more
// than leaf_capacity triangles splits into eight until max_depth. A triangle
// is stored in every leaf its surface overlaps, by the exact triangle–box
// separating-axis test (Akenine-Möller 2001, "Fast 3D triangle-box overlap
// testing"), which keeps fewer duplicates than the triangle's bounding box
// would. Nodes and leaf lists are flat arrays; a query allocates nothing
// beyond what `out` needs.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

struct OctreeSettings {
  /// Deepest level (root 0; at most 10, larger values are clamped); 0: chosen from the mesh, so
  /// that a leaf's edge is about four mean triangle edge lengths: ceil(log2(root edge / (4 · mean
  /// edge))), clamped to [1, 10]. For the 47.5k-triangle body (mean edge ≈ 1 cm, 1.7 m tall) that
  /// is 6: leaves ≈ 2.7 cm.
  int max_depth = 0;
  /// A cell with more triangles than this splits (until max_depth); 0: 8.
  int leaf_capacity = 0;
};

/// Whether the triangle abc and the box overlap (closed sets; Akenine-Möller
/// 2001's 13 separating axes: the box's 3, the triangle's normal, and the 9
/// cross products of their edges).
bool triangle_box_overlap(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c, const Eigen::AlignedBox3d& box);

class Octree {
 public:
  /// Builds over `mesh` (which must outlive the octree). An empty mesh
  /// gives an empty tree whose queries find nothing.
  explicit Octree(const TriangleMesh& mesh, const OctreeSettings& settings = {});

  /// Appends to `out` (not cleared) every triangle index stored in a leaf
  /// that the box (m, closed) overlaps, each once, in increasing order
  /// among the appended ones. Every triangle with a point in the box is
  /// among them.
  void query(const Eigen::AlignedBox3d& box, std::vector<int>& out) const;

  int depth() const { return depth_; }            ///< deepest leaf's level (root 0)
  int leaf_count() const { return leaf_count_; }  ///< leaves, empty ones included
  /// Triangles per non-empty leaf, on average (a triangle counted in every
  /// leaf it is stored in).
  double mean_triangles_per_leaf() const;
  const Eigen::AlignedBox3d& bounds() const { return root_; }  ///< the root cube (m)
  const TriangleMesh& mesh() const { return *mesh_; }

 private:
  struct Node {
    int first_child = -1;  ///< the eight children are first_child … first_child + 7; −1: leaf
    int begin = 0;         ///< leaf: its triangles are leaf_triangles_[begin, begin + count)
    int count = 0;
  };
  void build(int node, const Eigen::AlignedBox3d& box, std::vector<int>& triangles, int level);
  static Eigen::AlignedBox3d child_box(const Eigen::AlignedBox3d& box, int octant);

  const TriangleMesh* mesh_;
  int max_depth_ = 1;
  int leaf_capacity_ = 8;
  Eigen::AlignedBox3d root_;
  std::vector<Node> nodes_;
  std::vector<int> leaf_triangles_;
  int depth_ = 0;
  int leaf_count_ = 0;
};

}  // namespace toile
