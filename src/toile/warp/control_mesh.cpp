#include "toile/warp/control_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace toile {

ControlMesh make_control_mesh(const cv::Rect2f& rect, int rows, int cols) {
  ControlMesh m;
  m.rows = std::max(rows, 2);
  m.cols = std::max(cols, 2);
  m.points.resize(static_cast<std::size_t>(m.rows * m.cols));
  for (int r = 0; r < m.rows; ++r) {
    const float fy = static_cast<float>(r) / static_cast<float>(m.rows - 1);
    for (int c = 0; c < m.cols; ++c) {
      const float fx = static_cast<float>(c) / static_cast<float>(m.cols - 1);
      m.at(r, c) = {rect.x + fx * rect.width, rect.y + fy * rect.height};
    }
  }
  return m;
}

cv::Rect2f mesh_bounds(const ControlMesh& mesh) {
  if (mesh.points.empty()) return {};
  float x0 = mesh.points[0].x, x1 = x0, y0 = mesh.points[0].y, y1 = y0;
  for (const auto& p : mesh.points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

std::string FoldOver::describe() const {
  const std::string where = "row " + std::to_string(row) + ", column " + std::to_string(col);
  switch (kind) {
    case Kind::kRow:
      return "mesh folds over along a row: point (" + where +
             ") is not left of the next point in its row";
    case Kind::kColumn:
      return "mesh folds over along a column: point (" + where +
             ") is not above the next point in its column";
    case Kind::kCell:
      break;
  }
  return "mesh cell (" + where + ") is not a convex quadrilateral";
}

namespace {

float cross(cv::Point2f o, cv::Point2f a, cv::Point2f b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

std::optional<FoldOver> find_fold_over(const ControlMesh& mesh, bool require_convex_cells) {
  using Kind = FoldOver::Kind;
  if (mesh.rows < 2 || mesh.cols < 2 ||
      mesh.points.size() != static_cast<std::size_t>(mesh.rows * mesh.cols)) {
    return FoldOver{Kind::kCell, 0, 0};
  }
  for (int r = 0; r < mesh.rows; ++r) {
    for (int c = 0; c < mesh.cols; ++c) {
      const auto p = mesh.at(r, c);
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        return FoldOver{Kind::kCell, std::min(r, mesh.rows - 2), std::min(c, mesh.cols - 2)};
      }
    }
  }
  for (int r = 0; r < mesh.rows; ++r) {
    for (int c = 0; c + 1 < mesh.cols; ++c) {
      if (!(mesh.at(r, c + 1).x > mesh.at(r, c).x)) return FoldOver{Kind::kRow, r, c};
    }
  }
  for (int c = 0; c < mesh.cols; ++c) {
    for (int r = 0; r + 1 < mesh.rows; ++r) {
      if (!(mesh.at(r + 1, c).y > mesh.at(r, c).y)) return FoldOver{Kind::kColumn, r, c};
    }
  }
  if (!require_convex_cells) return std::nullopt;
  // Corners 0 top-left, 1 top-right, 2 bottom-right, 3 bottom-left: with y
  // pointing down, a convex, non-degenerate cell turns the same way at every
  // corner, and with rows and columns increasing that turn is positive.
  for (int r = 0; r + 1 < mesh.rows; ++r) {
    for (int c = 0; c + 1 < mesh.cols; ++c) {
      const cv::Point2f q[4] = {mesh.at(r, c), mesh.at(r, c + 1), mesh.at(r + 1, c + 1),
                                mesh.at(r + 1, c)};
      for (int k = 0; k < 4; ++k) {
        if (!(cross(q[k], q[(k + 1) % 4], q[(k + 2) % 4]) > 0.0f)) {
          return FoldOver{Kind::kCell, r, c};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace toile
