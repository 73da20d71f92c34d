#pragma once
// Control meshes of the mesh warp (docs/paper.md §2.2, §2.4): a rows × cols grid
// of control points. The source mesh is generated as a regular grid; the
// destination mesh has the same topology and is deformed by the user.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

namespace toile {

struct ControlMesh {
  int rows = 0;  ///< number of control-point rows (≥ 2)
  int cols = 0;  ///< number of control-point columns (≥ 2)
  /// Row-major control points in pixels: point (r, c) is points[r * cols + c].
  std::vector<cv::Point2f> points;

  cv::Point2f& at(int r, int c) { return points[static_cast<std::size_t>(r * cols + c)]; }
  const cv::Point2f& at(int r, int c) const {
    return points[static_cast<std::size_t>(r * cols + c)];
  }
  bool same_topology(const ControlMesh& o) const { return rows == o.rows && cols == o.cols; }
  friend bool operator==(const ControlMesh&, const ControlMesh&) = default;
};

/// A regular grid of `rows` × `cols` control points spanning `rect`
/// (corners on the rectangle's corners); fewer than 2 rows or columns are
/// raised to 2.
ControlMesh make_control_mesh(const cv::Rect2f& rect, int rows, int cols);

/// Axis-aligned bounds of the mesh's points.
cv::Rect2f mesh_bounds(const ControlMesh& mesh);

/// A place where a mesh folds over: two neighbouring points that cross along a
/// row (x must increase with the column) or a column (y must increase with
/// the row), or a cell that is not a convex quadrilateral.
struct FoldOver {
  enum class Kind { kRow, kColumn, kCell } kind;
  int row = 0;  ///< the cell's (or first point's) row
  int col = 0;  ///< the cell's (or first point's) column
  std::string describe() const;
};

/// Checks that a mesh can be warped: at least 2 × 2 points, finite
/// coordinates, strictly increasing x along every row, strictly increasing y
/// down every column (what the two-pass warp needs) and, when
/// `require_convex_cells`, every cell a convex quadrilateral with positive
/// orientation (what a unique inverse bilinear map needs). Returns the first
/// problem found, or nothing when the mesh is valid. Non-finite coordinates
/// are reported as a cell problem.
std::optional<FoldOver> find_fold_over(const ControlMesh& mesh, bool require_convex_cells);

}  // namespace toile
