#include "toile/sim/cloth_model.hpp"

#include <cmath>
#include <string>

#include "toile/error.hpp"

namespace toile {

namespace {

constexpr double kMetresPerCm = 0.01;

bool finite(const Eigen::Vector3d& p) {
  return p.allFinite();
}

[[noreturn]] void fail(const std::string& what) {
  throw InputError("cloth model: " + what);
}

void check_particle(int index, int count, const std::string& where) {
  if (index < 0 || index >= count) {
    fail(where + " names particle " + std::to_string(index) + ", outside 0.." +
         std::to_string(count - 1));
  }
}

}  // namespace

Spring make_spring(const ClothModel& model, int a, int b, SpringKind kind) {
  const Eigen::Vector2d d = model.uv_cm[b] - model.uv_cm[a];
  const double length_cm = d.norm();
  Spring spring;
  spring.a = a;
  spring.b = b;
  spring.kind = kind;
  spring.rest_length = kind == SpringKind::kSeam ? 0.0 : length_cm * kMetresPerCm;
  spring.warp_share = length_cm > 0.0 ? d.y() * d.y() / (length_cm * length_cm) : 0.0;
  return spring;
}

Triangle make_triangle(const ClothModel& model, int v0, int v1, int v2) {
  return Triangle{{v0, v1, v2},
                  {model.uv_cm[v0], model.uv_cm[v1], model.uv_cm[v2]},
                  static_cast<std::size_t>(v0) < model.piece.size()
                      ? model.piece[static_cast<std::size_t>(v0)]
                      : 0};
}

double rest_area(const Triangle& triangle) {
  const Eigen::Vector2d e1 = triangle.uv_cm[1] - triangle.uv_cm[0];
  const Eigen::Vector2d e2 = triangle.uv_cm[2] - triangle.uv_cm[0];
  const double area_cm2 = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
  return area_cm2 * kMetresPerCm * kMetresPerCm;
}

TriangleMesh cloth_surface(const ClothModel& model) {
  TriangleMesh mesh;
  mesh.positions = model.positions;
  mesh.triangles.reserve(model.triangles.size());
  for (const Triangle& t : model.triangles) mesh.triangles.push_back(t.v);
  return mesh;
}

std::vector<double> particle_areas(const ClothModel& model) {
  std::vector<double> areas(model.positions.size(), 0.0);
  for (const Triangle& t : model.triangles) {
    const double third = rest_area(t) / 3.0;
    for (int v : t.v) areas[v] += third;
  }
  return areas;
}

void validate_cloth_model(const ClothModel& model) {
  const int n = model.particle_count();
  if (n == 0) fail("no particles");
  if (model.uv_cm.size() != model.positions.size() ||
      model.piece.size() != model.positions.size()) {
    fail("positions, uv_cm and piece must have one entry per particle (" + std::to_string(n) + ")");
  }
  for (int i = 0; i < n; ++i) {
    if (!finite(model.positions[i]) || !model.uv_cm[i].allFinite()) {
      fail("particle " + std::to_string(i) + " has a non-finite position or uv");
    }
  }
  for (std::size_t s = 0; s < model.springs.size(); ++s) {
    const Spring& spring = model.springs[s];
    const std::string where = "spring " + std::to_string(s);
    check_particle(spring.a, n, where);
    check_particle(spring.b, n, where);
    if (spring.a == spring.b)
      fail(where + " joins particle " + std::to_string(spring.a) + " to itself");
    const bool seam = spring.kind == SpringKind::kSeam;
    if (!std::isfinite(spring.rest_length) || spring.rest_length < 0.0 ||
        (!seam && spring.rest_length == 0.0)) {
      fail(where + " has rest length " + std::to_string(spring.rest_length) +
           " m; expected > 0 (0 only for seam springs)");
    }
    if (!(spring.warp_share >= 0.0 && spring.warp_share <= 1.0)) {
      fail(where + " has warp share " + std::to_string(spring.warp_share) + ", outside [0, 1]");
    }
  }
  std::vector<bool> has_area(n, false);
  for (std::size_t t = 0; t < model.triangles.size(); ++t) {
    const Triangle& tri = model.triangles[t];
    const std::string where = "triangle " + std::to_string(t);
    for (int v : tri.v) check_particle(v, n, where);
    if (tri.v[0] == tri.v[1] || tri.v[1] == tri.v[2] || tri.v[0] == tri.v[2]) {
      fail(where + " repeats a particle");
    }
    const double area = rest_area(tri);
    if (!(area > 0.0)) {
      fail(where + " has rest area " + std::to_string(area) +
           " m²; expected > 0 (corners counter-clockwise in uv)");
    }
    for (int v : tri.v) has_area[v] = true;
  }
  std::vector<bool> fixed(n, false);
  for (int f : model.fixed) {
    check_particle(f, n, "the fixed list");
    fixed[f] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (!has_area[i] && !fixed[i]) {
      fail("particle " + std::to_string(i) + " is in no triangle, so it has no mass");
    }
  }
  for (std::size_t c = 0; c < model.constraints.size(); ++c) {
    check_particle(model.constraints[c].particle, n, "constraint " + std::to_string(c));
    if (!finite(model.constraints[c].position)) {
      fail("constraint " + std::to_string(c) + " has a non-finite target");
    }
  }
  for (std::size_t s = 0; s < model.seams.size(); ++s) {
    const std::string where = "seam pair " + std::to_string(s);
    check_particle(model.seams[s].a, n, where);
    check_particle(model.seams[s].b, n, where);
    if (model.seams[s].a == model.seams[s].b) fail(where + " sews a particle to itself");
  }
  for (std::size_t s = 0; s < model.sliders.size(); ++s) {
    const SeamSlider& slider = model.sliders[s];
    const std::string where = "seam slider " + std::to_string(s);
    for (const int p : {slider.particle, slider.a, slider.b}) check_particle(p, n, where);
    if (slider.particle == slider.a || slider.particle == slider.b) {
      fail(where + " slides a particle along itself");
    }
    if (!(slider.t >= 0.0 && slider.t <= 1.0)) fail(where + " has t outside [0, 1]");
  }
}

}  // namespace toile
