#pragma once
// The convex hull's perimeter of a cross-section's points: the girth a tape
// measures around a body section (it bridges concavities, as a tape does).
// Shared by the avatar's girth matching and by the landmark finder.

#include <vector>

#include <Eigen/Core>

namespace toile {

/// Perimeter of the convex hull of `points` (Andrew's monotone chain); 0 for
/// fewer than 3 points.
double convex_hull_perimeter(std::vector<Eigen::Vector2d> points);

}  // namespace toile
