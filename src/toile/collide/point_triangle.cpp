#include "toile/collide/point_triangle.hpp"

#include <cmath>

namespace toile {

std::optional<double> plane_crossing_time(const Eigen::Vector3d& p0, const Eigen::Vector3d& v,
                                          const Eigen::Vector3d& a, const Eigen::Vector3d& n,
                                          double parallel_tolerance) {
  const double vn = v.dot(n);
  if (!(std::abs(vn) > parallel_tolerance * v.norm() * n.norm())) return std::nullopt;
  const double t = (a.dot(n) - p0.dot(n)) / vn;  // Eq. 9
  if (!(t >= 0.0 && t <= 1.0)) return std::nullopt;
  return t;
}

std::optional<Eigen::Vector3d> barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denom = d00 * d11 - d01 * d01;  // |v0 × v1|²
  const double longest = std::max({d00, d11, (c - b).squaredNorm()});
  if (!(denom > 1e-14 * longest * longest)) return std::nullopt;
  const double v = (d11 * d20 - d01 * d21) / denom;
  const double w = (d00 * d21 - d01 * d20) / denom;
  return Eigen::Vector3d(1.0 - v - w, v, w);
}

bool inside_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, double tolerance) {
  const std::optional<Eigen::Vector3d> uvw = barycentric(p, a, b, c);
  return uvw && uvw->minCoeff() >= -tolerance;
}

namespace {

// Nearest point of segment pq to x, with the edge or vertex it lies on.
ClosestPoint closest_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& p,
                                const Eigen::Vector3d& q, TriangleFeature at_p,
                                TriangleFeature at_q, TriangleFeature edge) {
  const Eigen::Vector3d d = q - p;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? (x - p).dot(d) / len2 : 0.0;
  if (t <= 0.0) return {p, at_p};
  if (t >= 1.0) return {q, at_q};
  return {p + t * d, edge};
}

}  // namespace

ClosestPoint closest_point_and_feature(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  using F = TriangleFeature;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, F::kVertexA};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, F::kVertexB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);  // d1 ≥ 0 ≥ d3, not both 0 (else vertex a)
    return {a + v * ab, F::kEdgeAB};
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, F::kVertexC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, F::kEdgeCA};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), F::kEdgeBC};
  }
  const double denom = va + vb + vc;  // |ab × ac|² ≥ 0
  if (!(denom > 0.0)) {
    // Degenerate (collinear) triangle: the nearest of its three edges.
    ClosestPoint best = closest_on_segment(p, a, b, F::kVertexA, F::kVertexB, F::kEdgeAB);
    for (const ClosestPoint& other :
         {closest_on_segment(p, b, c, F::kVertexB, F::kVertexC, F::kEdgeBC),
          closest_on_segment(p, c, a, F::kVertexC, F::kVertexA, F::kEdgeCA)}) {
      if ((other.point - p).squaredNorm() < (best.point - p).squaredNorm()) best = other;
    }
    return best;
  }
  const double v = vb / denom, w = vc / denom;
  return {a + ab * v + ac * w, F::kFace};
}

}  // namespace toile
