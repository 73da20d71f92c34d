#include "toile/avatar/body_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "toile/error.hpp"

namespace toile {
namespace {

using Eigen::Vector3d;

// The body's surface as area-weighted points (triangle centroids), so a
// finely meshed face or hand weighs no more than its area.
struct Surface {
  std::vector<Vector3d> points;
  std::vector<double> weights;
  Vector3d lo = Vector3d::Constant(1e300), hi = Vector3d::Constant(-1e300);
};

Surface surface_of(const TriangleMesh& mesh) {
  Surface s;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.positions[static_cast<std::size_t>(t[0])];
    const Vector3d& b = mesh.positions[static_cast<std::size_t>(t[1])];
    const Vector3d& c = mesh.positions[static_cast<std::size_t>(t[2])];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    if (!(w > 0)) continue;
    s.points.push_back((a + b + c) / 3.0);
    s.weights.push_back(w);
  }
  for (const Vector3d& p : mesh.positions) s.lo = s.lo.cwiseMin(p), s.hi = s.hi.cwiseMax(p);
  return s;
}

// How far the surface's distribution along `axis` is from its mirror image
// about the middle: 0 symmetric, up to 2.
double asymmetry(const Surface& s, int axis) {
  constexpr int kBins = 32;
  std::array<double, kBins> h{};
  const double lo = s.lo[axis], span = std::max(s.hi[axis] - lo, 1e-12);
  double total = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const int bin =
        std::clamp(static_cast<int>((s.points[i][axis] - lo) / span * kBins), 0, kBins - 1);
    h[static_cast<std::size_t>(bin)] += s.weights[i];
    total += s.weights[i];
  }
  double diff = 0;
  for (int b = 0; b < kBins; ++b)
    diff += std::abs(h[static_cast<std::size_t>(b)] - h[static_cast<std::size_t>(kBins - 1 - b)]);
  return diff / std::max(total, 1e-300);
}

// The weighted mean of `along` over the points whose `up` coordinate lies in
// [from, to] (shares of the height from the end `feet` says, +1 low end).
struct SlabStats {
  double weight = 0, mean = 0, min = 1e300, max = -1e300;
};
SlabStats slab(const Surface& s, int up, int feet, double from, double to, int along) {
  const double H = s.hi[up] - s.lo[up];
  SlabStats out;
  double sum = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double h = feet > 0 ? s.points[i][up] - s.lo[up] : s.hi[up] - s.points[i][up];
    if (h < from * H || h > to * H) continue;
    out.weight += s.weights[i];
    sum += s.weights[i] * s.points[i][along];
    out.min = std::min(out.min, s.points[i][along]);
    out.max = std::max(out.max, s.points[i][along]);
  }
  out.mean = out.weight > 0 ? sum / out.weight : 0.0;
  return out;
}

// The share of an end slab's surface within a few cm of the body's middle
// across it: small at the feet (two apart), large at the head.
double middle_share(const Surface& s, int up, int width, int end, double centre) {
  const double H = s.hi[up] - s.lo[up];
  double inside = 0, total = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double h = end > 0 ? s.points[i][up] - s.lo[up] : s.hi[up] - s.points[i][up];
    if (h > 0.04 * H) continue;
    total += s.weights[i];
    if (std::abs(s.points[i][width] - centre) < 0.03 * H) inside += s.weights[i];
  }
  return total > 0 ? inside / total : 0.0;
}

const char* axis_name(int axis, int sign) {
  static constexpr std::array<std::array<const char*, 2>, 3> kNames = {
      {{"+x", "-x"}, {"+y", "-y"}, {"+z", "-z"}}};
  return kNames[static_cast<std::size_t>(axis)][sign > 0 ? 0 : 1];
}

}  // namespace

BodyFrame standing_frame(const TriangleMesh& mesh, bool find_up) {
  const Surface s = surface_of(mesh);
  if (s.points.empty()) throw InputError("the body has no triangles of any area");
  BodyFrame frame;
  const Vector3d extent = s.hi - s.lo;
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  int up = 1, width = 0, depth = 2;
  if (find_up) {
    depth = order[2];
    const int a = order[0], b = order[1];
    // Arms down, the height is far the longest; in a T-pose the arms span
    // as much: then the less mirror-symmetric of the two.
    up = extent[a] > 1.3 * extent[b] || asymmetry(s, a) >= asymmetry(s, b) ? a : b;
    width = up == a ? b : a;
  } else {
    width = extent.x() >= extent.z() ? 0 : 2;
    depth = 2 - width;
  }
  // The feet's end of the height.
  double centre = 0, total = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    centre += s.weights[i] * s.points[i][width];
    total += s.weights[i];
  }
  centre /= total;
  int feet = 1;
  if (find_up) {
    const double low = middle_share(s, up, width, 1, centre);
    const double high = middle_share(s, up, width, -1, centre);
    if (std::abs(low - high) > 0.3) {
      feet = low < high ? 1 : -1;
    } else {
      double mean = 0;
      for (std::size_t i = 0; i < s.points.size(); ++i) mean += s.weights[i] * s.points[i][up];
      mean /= total;
      feet = mean > 0.5 * (s.lo[up] + s.hi[up]) ? 1 : -1;
      frame.notes.push_back(std::string("up axis: ") + axis_name(up, feet) +
                            ", the feet's end told by the surface lying mostly above the middle "
                            "(the feet are together)");
    }
  }
  // The front: where the feet point, else the nose.
  const SlabStats soles = slab(s, up, feet, 0.0, 0.03, depth);
  const SlabStats shins = slab(s, up, feet, 0.08, 0.14, depth);
  int front = 1;
  const double H = extent[up];
  if (soles.weight > 0 && shins.weight > 0 && std::abs(soles.mean - shins.mean) > 0.01 * H) {
    front = soles.mean > shins.mean ? 1 : -1;
  } else {
    const SlabStats face = slab(s, up, feet, 0.87, 0.93, depth);
    front = face.max - face.mean > face.mean - face.min ? 1 : -1;
    frame.notes.push_back(std::string("facing ") + axis_name(depth, front) +
                          ", told by the face (no feet to tell it)");
  }
  Vector3d new_y = Vector3d::Zero(), new_z = Vector3d::Zero();
  new_y[up] = feet;
  new_z[depth] = front;
  const Vector3d new_x = new_y.cross(new_z);
  frame.rotation.row(0) = new_x.transpose();
  frame.rotation.row(1) = new_y.transpose();
  frame.rotation.row(2) = new_z.transpose();
  if (!frame.rotation.isIdentity()) {
    frame.notes.push_back(std::string("the body stands ") + axis_name(up, feet) + " up and faces " +
                          axis_name(depth, front) +
                          " in its file: turned to stand y up, facing +z (found from the body; "
                          "--up and --facing say otherwise)");
  }
  return frame;
}

}  // namespace toile
