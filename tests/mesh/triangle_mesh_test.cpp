#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "toile/error.hpp"
#include "toile/mesh/triangle_mesh.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

// A unit cube's corner: three faces meet with right angles, so the
// angle-weighted normal is the diagonal whatever the faces' triangulation.
TEST(VertexNormals, CubeCornerIsTheDiagonalWhateverTheSplit) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0),
                 V(0, 0, 1), V(0, 1, 1), V(1, 0, 1)};
  // Faces at the origin, seen from outside the cube [0,1]³ (outward −x, −y, −z).
  m.triangles = {{0, 2, 1}, {0, 3, 2},  // z = 0, split into two
                 {0, 4, 5}, {0, 5, 3},  // x = 0, split into two
                 {0, 1, 6}, {0, 6, 4}};
  const auto n = vertex_normals(m);
  const V expected = V(-1, -1, -1).normalized();
  EXPECT_NEAR((n[0] - expected).norm(), 0.0, 1e-12);
}

TEST(VertexNormals, IsolatedVertexGetsUp) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(5, 5, 5)};
  m.triangles = {{0, 1, 2}};
  const auto n = vertex_normals(m);
  EXPECT_EQ(n[0], V(0, 0, 1));
  EXPECT_EQ(n[3], V(0, 1, 0));
}

TEST(MeshBounds, SpansTheVertices) {
  TriangleMesh m;
  m.positions = {V(0, -1, 2), V(3, 1, -2)};
  const auto box = mesh_bounds(m);
  EXPECT_EQ(box.min(), V(0, -1, -2));
  EXPECT_EQ(box.max(), V(3, 1, 2));
}

TEST(ValidateMesh, NamesTheProblem) {
  TriangleMesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  m.triangles = {{0, 1, 2}};
  EXPECT_NO_THROW(validate_mesh(m, "body.obj"));
  m.triangles = {{0, 1, 3}};
  EXPECT_THROW(
      {
        try {
          validate_mesh(m, "body.obj");
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "body.obj: triangle 0 refers to vertex 3 of 3");
          throw;
        }
      },
      InputError);
  m.triangles = {{0, 1, 1}};
  EXPECT_THROW(validate_mesh(m, "body.obj"), InputError);
  m.triangles = {{0, 1, 2}};
  m.positions[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate_mesh(m, "body.obj"), InputError);
}

}  // namespace
}  // namespace toile
