#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/mesh_test_util.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile {
namespace {

using testing::box;
using testing::has_warning;
using V = Eigen::Vector3d;

TEST(CheckMesh, BoxIsClosedConsistentOnePieceWithItsVolume) {
  const MeshCheck c = check_mesh(box(V(2, 3, 4)));
  EXPECT_TRUE(c.closed());
  EXPECT_EQ(c.boundary_edges, 0);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_EQ(c.components, 1);
  EXPECT_NEAR(c.signed_volume_m3, 24.0, 1e-12);
  EXPECT_TRUE(mesh_warnings(c).empty());
}

// A box split at every triangle (as STL stores it, or as uv seams split a
// mesh) is the same surface once welded.
TEST(CheckMesh, WeldsVerticesAtTheSamePlace) {
  const TriangleMesh welded = box(V(1, 1, 1));
  TriangleMesh soup;
  for (const auto& t : welded.triangles) {
    const int base = soup.vertex_count();
    for (int v : t) soup.positions.push_back(welded.positions[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const MeshCheck c = check_mesh(soup);
  EXPECT_TRUE(c.closed());
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_EQ(c.components, 1);
  EXPECT_NEAR(c.signed_volume_m3, 1.0, 1e-12);
}

// Vertices merely close (closed lips: two sheets touching) are not one
// vertex; only copies within 1e-9 of the size are.
TEST(CheckMesh, KeepsCloseButDistinctVerticesApart) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 0, 0), V(0, 1, 1e-7), V(1, 1, 0)};
  m.triangles = {{0, 1, 2}, {3, 5, 4}};
  EXPECT_EQ(check_mesh(m).boundary_edges, 6);
  EXPECT_EQ(check_mesh(m).components, 1);  // through the copied vertex 1 = 3
  m.positions[4] = V(0, 1, 1e-10);
  EXPECT_EQ(check_mesh(m).boundary_edges, 4);
  EXPECT_EQ(check_mesh(m).inconsistent_edges, 0);
}

TEST(CheckMesh, InsideOutBoxHasNegativeVolume) {
  TriangleMesh m = box(V(1, 2, 3));
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed());
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_NEAR(c.signed_volume_m3, -6.0, 1e-12);
  EXPECT_TRUE(has_warning(mesh_warnings(c), "wound inward"));
}

TEST(CheckMesh, MissingTriangleLeavesThreeBoundaryEdges) {
  TriangleMesh m = box(V(1, 1, 1));
  m.triangles.pop_back();
  const MeshCheck c = check_mesh(m);
  EXPECT_FALSE(c.closed());
  EXPECT_EQ(c.boundary_edges, 3);
  EXPECT_EQ(c.non_manifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_TRUE(has_warning(mesh_warnings(c), "3 boundary edges: the surface has holes"));
}

// One triangle flipped: each of its three edges is now run the same way by
// both of its triangles.
TEST(CheckMesh, FlippedTriangleMakesThreeInconsistentEdges) {
  TriangleMesh m = box(V(1, 1, 1));
  std::swap(m.triangles[4][1], m.triangles[4][2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed());
  EXPECT_EQ(c.inconsistent_edges, 3);
  EXPECT_TRUE(has_warning(mesh_warnings(c), "3 inconsistent edges"));
}

// Three fins on one edge: the shared edge is non-manifold; each fin's two
// other edges are boundary.
TEST(CheckMesh, CountsANonManifoldEdge) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(0, 0, 1), V(1, 0, 0), V(0, 1, 0), V(-1, -1, 0)};
  m.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.non_manifold_edges, 1);
  EXPECT_EQ(c.boundary_edges, 6);
  EXPECT_EQ(c.components, 1);
  EXPECT_FALSE(c.closed());
  EXPECT_TRUE(has_warning(mesh_warnings(c), "1 non-manifold edge:"));
}

TEST(CheckMesh, CountsSeparatePieces) {
  TriangleMesh m = box(V(1, 1, 1));
  const TriangleMesh other = box(V(1, 1, 1));
  for (const auto& t : other.triangles) {
    m.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  }
  for (const V& p : other.positions) m.positions.push_back(p + V(3, 0, 0));
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.components, 2);
  EXPECT_TRUE(c.closed());
  EXPECT_NEAR(c.signed_volume_m3, 2.0, 1e-12);
  EXPECT_TRUE(has_warning(mesh_warnings(c), "2 separate pieces"));
}

TEST(CheckMesh, EmptyMeshHasNoPieces) {
  const MeshCheck c = check_mesh(TriangleMesh{});
  EXPECT_EQ(c.components, 0);
  EXPECT_TRUE(has_warning(mesh_warnings(c), "no triangles"));
}

}  // namespace
}  // namespace toile
