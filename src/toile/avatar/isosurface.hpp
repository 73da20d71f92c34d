#pragma once
// Polygonizing a sampled implicit surface and smoothing the result: the
// machinery under the built-in avatar, kept apart so it can be tested on
// shapes with known answers (spheres, tori).
//
// Marching tetrahedra rather than marching cubes: each grid cell is split into
// the six tetrahedra of Kuhn's (Freudenthal's) triangulation, all sharing the
// cell's main diagonal, and the zero set of the piecewise-linear interpolant
// is taken in each. The interpolant is continuous across faces, so the result
// is a closed 2-manifold wherever the surface stays inside the grid, with none
// of the face ambiguities of Lorensen & Cline's 1987 cube table (Doi & Koide
// 1991, "An efficient method of triangulating equi-valued surfaces by using
// tetrahedral cells"; Treece, Prager & Gee 1999).

#include <vector>

#include <Eigen/Core>

#include "toile/mesh/triangle_mesh.hpp"

namespace toile {

/// Samples of a scalar field on a regular grid: value(i, j, k) at
/// origin + cell · (i, j, k). Negative inside, positive (or zero) outside.
struct ScalarGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< m
  double cell = 0.01;                                ///< m, edge of a grid cell
  int nx = 0, ny = 0, nz = 0;                        ///< samples along x, y, z
  std::vector<float> values;                         ///< index i + nx · (j + ny · k)

  float at(int i, int j, int k) const {
    return values[static_cast<size_t>(i) +
                  static_cast<size_t>(nx) *
                      (static_cast<size_t>(j) + static_cast<size_t>(ny) * static_cast<size_t>(k))];
  }
};

/// The zero set of the grid's piecewise-linear interpolant (marching
/// tetrahedra, above), triangles counter-clockwise seen from the positive
/// side. A vertex lies on each grid edge (axis or Kuhn diagonal) whose ends
/// change sign, at the linear interpolation; a zero sample counts as outside,
/// which keeps the result manifold. Samples on the grid's boundary layer must
/// be positive for the result to be closed.
TriangleMesh polygonize(const ScalarGrid& grid);

/// Keeps only the connected component (through shared vertices) with the
/// most triangles, dropping unused vertices; normals and uvs are dropped.
void keep_largest_component(TriangleMesh& mesh);

/// Taubin's λ|μ smoothing (Taubin 1995, "A signal processing approach to fair
/// surface design"): each iteration moves every vertex by λ times the umbrella
/// Laplacian (mean of its neighbours minus itself), then by μ times the new
/// one; with μ < −λ < 0 the low frequencies pass and the surface does not
/// shrink as plain Laplacian smoothing does. Defaults λ = 0.5, μ = −0.53
/// (pass-band k_PB = 1/λ + 1/μ ≈ 0.113).
void taubin_smooth(TriangleMesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53);

}  // namespace toile
