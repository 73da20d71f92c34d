#include "studio/mesh_edit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toile::studio {

float falloff_weight(float d, float radius) {
  if (radius <= 0.0f) return d <= 0.0f ? 1.0f : 0.0f;
  if (d >= radius) return 0.0f;
  const float t = 1.0f - (d / radius) * (d / radius);
  return t * t;
}

ControlMesh displace_points(const ControlMesh& start, const std::vector<int>& selected,
                            cv::Point2f delta, float falloff_px) {
  ControlMesh out = start;
  if (selected.empty()) return out;
  for (std::size_t i = 0; i < start.points.size(); ++i) {
    float d = std::numeric_limits<float>::infinity();
    for (const int s : selected) {
      d = std::min(d, static_cast<float>(
                          cv::norm(start.points[i] - start.points[static_cast<std::size_t>(s)])));
    }
    const bool is_selected =
        std::find(selected.begin(), selected.end(), static_cast<int>(i)) != selected.end();
    const float w = is_selected ? 1.0f : falloff_weight(d, falloff_px);
    out.points[i] += w * delta;
  }
  return out;
}

MeshDrag drag_mesh_points(const ControlMesh& start, const std::vector<int>& selected,
                          cv::Point2f delta, float falloff_px, bool require_convex_cells) {
  MeshDrag drag;
  drag.mesh = displace_points(start, selected, delta, falloff_px);
  const std::optional<FoldOver> fold = find_fold_over(drag.mesh, require_convex_cells);
  if (!fold) return drag;
  drag.refused = true;
  drag.reason = fold->describe();
  // The largest allowed fraction: `lo` is always allowed (the start is), `hi` never.
  float lo = 0.0f, hi = 1.0f;
  while (hi - lo > 1.0f / 1024.0f) {
    const float mid = 0.5f * (lo + hi);
    if (find_fold_over(displace_points(start, selected, mid * delta, falloff_px),
                       require_convex_cells)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  drag.fraction = lo;
  drag.mesh = displace_points(start, selected, lo * delta, falloff_px);
  return drag;
}

int nearest_point(const ControlMesh& mesh, cv::Point2f p, float radius) {
  int best = -1;
  double best_d = radius;
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const double d = cv::norm(mesh.points[i] - p);
    if (d <= best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<int> points_in_rect(const ControlMesh& mesh, const cv::Rect2f& rect) {
  std::vector<int> out;
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    if (rect.contains(mesh.points[i])) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace toile::studio
