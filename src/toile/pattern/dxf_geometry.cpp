#include "toile/pattern/dxf_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "toile/error.hpp"

namespace toile {
namespace {

std::string mm_text(double cm) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f mm", 10.0 * cm);
  return t;
}

Vec2 reflect(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  const Vec2 foot = a + (p - a).dot(d) * d;
  return 2.0 * foot - p;
}

}  // namespace

double distance_to_line(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = (b - a).normalized();
  const Vec2 r = p - a;
  return std::abs(r.x() * d.y() - r.y() * d.x());
}

std::vector<Vec2> chain_loop(std::vector<Polyline> segments, const std::string& what,
                             const std::string& where, std::vector<std::string>& notes) {
  std::erase_if(segments, [](const Polyline& s) { return s.points.size() < 2; });
  if (segments.empty()) {
    throw InputError(where + ": the " + what + " has no segment of two points or more");
  }
  for (Polyline& s : segments) {
    // A closing vertex repeated.
    if (s.points.size() > 2 && (s.points.front() - s.points.back()).norm() <= kJoinCm) {
      s.points.pop_back();
      s.closed = true;
    }
  }
  std::vector<const Polyline*> closed;
  for (const Polyline& s : segments) {
    if (s.closed && s.points.size() >= 3) closed.push_back(&s);
  }
  if (!closed.empty()) {
    const auto largest = *std::max_element(closed.begin(), closed.end(), [](auto* a, auto* b) {
      return std::abs(outline_area(a->points)) < std::abs(outline_area(b->points));
    });
    if (segments.size() > 1) {
      notes.push_back(where + ": " + std::to_string(segments.size() - 1) + " more " + what +
                      " polyline(s) beside the closed one, left out");
    }
    return largest->points;
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<Vec2> loop = segments.front().points;
  used[0] = true;
  // Until the chain comes back to where it started.
  while (loop.size() < 3 || (loop.front() - loop.back()).norm() > kJoinCm) {
    int best = -1;
    bool reversed = false;
    double best_gap = kJoinCm;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (used[k] || segments[k].points.empty()) continue;
      const double to_front = (segments[k].points.front() - loop.back()).norm();
      const double to_back = (segments[k].points.back() - loop.back()).norm();
      if (std::min(to_front, to_back) <= best_gap) {
        best = static_cast<int>(k);
        reversed = to_back < to_front;
        best_gap = std::min(to_front, to_back);
      }
    }
    if (best < 0) break;
    used[static_cast<std::size_t>(best)] = true;
    std::vector<Vec2> next = segments[static_cast<std::size_t>(best)].points;
    if (reversed) std::reverse(next.begin(), next.end());
    loop.insert(loop.end(), next.begin() + 1, next.end());
  }
  const double gap = (loop.front() - loop.back()).norm();
  if (gap > kJoinCm) {
    char end[80];
    std::snprintf(end, sizeof end, "(%.6g, %.6g) cm", loop.back().x(), loop.back().y());
    throw InputError(where + ": the " + what + " does not close: it ends at " + end + ", " +
                     mm_text(gap) + " from where it starts, and no segment continues it");
  }
  loop.pop_back();
  if (loop.size() < 3) {
    throw InputError(where + ": the " + what +
                     " has fewer than three points, so it encloses "
                     "nothing");
  }
  const auto left = std::count(used.begin(), used.end(), false);
  if (left > 0) {
    notes.push_back(where + ": " + std::to_string(left) + " " + what +
                    " segment(s) not on the closed loop, left out");
  }
  return loop;
}

bool unfold(Piece& p, std::vector<Vec2>& turn_points, const Vec2& a, const Vec2& b) {
  const int n = static_cast<int>(p.outline.size());
  std::vector<bool> on(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    on[static_cast<std::size_t>(i)] =
        distance_to_line(p.outline[static_cast<std::size_t>(i)], a, b) <= kJoinCm;
  }
  // The fold is one run of vertices on the line: from `first` to `last`.
  int last = -1;
  for (int i = 0; i < n; ++i) {
    if (on[static_cast<std::size_t>(i)] && !on[static_cast<std::size_t>((i + 1) % n)]) {
      if (last >= 0) return false;  // the line touches the outline in two places
      last = i;
    }
  }
  if (last < 0) return false;
  int first = last;
  while (on[static_cast<std::size_t>((first - 1 + n) % n)] && (first - 1 + n) % n != last) {
    first = (first - 1 + n) % n;
  }
  if (first == last) return false;  // the line only touches a corner
  std::vector<Vec2> half;           // last … first, off the line between
  for (int i = last;; i = (i + 1) % n) {
    half.push_back(p.outline[static_cast<std::size_t>(i)]);
    if (i == first) break;
  }
  std::vector<Vec2> full = half;
  for (auto it = half.rbegin() + 1; it + 1 != half.rend(); ++it) full.push_back(reflect(*it, a, b));
  p.outline = std::move(full);
  const auto mirror_points = [&](std::vector<Vec2>& points) {
    const std::size_t count = points.size();
    for (std::size_t k = 0; k < count; ++k) {
      if (distance_to_line(points[k], a, b) > kJoinCm) points.push_back(reflect(points[k], a, b));
    }
  };
  mirror_points(p.drill_holes);
  mirror_points(turn_points);
  const std::size_t notches = p.notches.size();
  for (std::size_t k = 0; k < notches; ++k) {
    if (distance_to_line(p.notches[k].at_cm, a, b) <= kJoinCm) continue;
    Notch m = p.notches[k];
    m.at_cm = reflect(m.at_cm, a, b);
    const double line_deg = std::atan2((b - a).y(), (b - a).x()) * 180.0 / M_PI;
    m.angle_deg = 2.0 * line_deg - m.angle_deg;
    p.notches.push_back(m);
  }
  const std::size_t lines = p.internal_lines.size();
  for (std::size_t k = 0; k < lines; ++k) {
    std::vector<Vec2> m;
    for (const Vec2& v : p.internal_lines[k]) m.push_back(reflect(v, a, b));
    p.internal_lines.push_back(std::move(m));
  }
  return true;
}

std::vector<NamedEdge> edges_at(const std::vector<Vec2>& outline,
                                const std::vector<Vec2>& turn_points) {
  std::vector<int> corners;
  for (const Vec2& t : turn_points) {
    int best = 0;
    for (int i = 1; i < static_cast<int>(outline.size()); ++i) {
      if ((outline[static_cast<std::size_t>(i)] - t).squaredNorm() <
          (outline[static_cast<std::size_t>(best)] - t).squaredNorm()) {
        best = i;
      }
    }
    if ((outline[static_cast<std::size_t>(best)] - t).norm() <= kJoinCm) corners.push_back(best);
  }
  return edges_between(std::move(corners));
}

}  // namespace toile
