#include "toile/avatar/avatar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <tbb/parallel_for.h>
#include <Eigen/Geometry>

#include "toile/avatar/body_model.hpp"
#include "toile/avatar/isosurface.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

using avatar_model::BodyModel;
using avatar_model::Section;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------
// Size table (cm). Sources, honestly:
// * Women's bust / waist / hip: the German women's size numbers for the
//   "normal" figure at 168 cm height, 4 cm per size in all three girths,
//   size 38 = 88 / 72 / 96 (as in the Hohenstein / DOB-derived charts that
//   pattern publishers print; EN 13402-3 uses the same 4 cm bust steps). The
//   table text itself could not be checked while this was written, and above
//   size 44 the published charts grow by 6 cm per size; here 46 keeps 4 cm.
// * Men's chest: the German size number is half the chest girth (46 → 92 cm);
//   waist and seat steps (4 and 3 cm) and heights (172 … 186 cm) as in the
//   same kind of men's charts, likewise unchecked.
// * Everything else (underbust, neck, shoulder width, arm length, upper arm,
//   wrist, inseam, thigh, knee, calf, ankle) is estimated: typical adult
//   proportions graded linearly per size, not from a table.
std::vector<AvatarSize> build_sizes() {
  std::vector<AvatarSize> sizes;
  for (int step = 0; step <= 6; ++step) {  // women 34 … 46
    const double s = step - 2;             // 0 at size 38
    BodyMeasurements m;
    m.female = true;
    m.height = 168;
    m.bust = 88 + 4 * s;
    m.underbust = m.bust - 13;  // a B cup (EN 13402: cup = bust − underbust ≈ 12–14 cm)
    m.waist = 72 + 4 * s;
    m.hip = 96 + 4 * s;
    m.neck = 34 + 0.8 * s;
    m.shoulder_width = 38 + 0.6 * s;
    m.arm_length = 59.5 + 0.3 * s;
    m.upper_arm = 28 + 1.5 * s;
    m.wrist = 15.5 + 0.4 * s;
    m.inseam = 78;
    m.thigh = 55 + 2.2 * s;
    m.knee = 36 + 1.0 * s;
    m.calf = 35 + 1.0 * s;
    m.ankle = 22 + 0.5 * s;
    sizes.push_back({"women-" + std::to_string(38 + 2 * static_cast<int>(s)), m});
  }
  const std::array<double, 6> heights = {172, 176, 180, 182, 184, 186};
  for (int step = 0; step < 6; ++step) {  // men 46 … 56
    const double s = step;
    BodyMeasurements m;
    m.female = false;
    m.height = heights[static_cast<size_t>(step)];
    m.bust = 92 + 4 * s;
    m.underbust = m.bust - 6;
    m.waist = 80 + 4 * s;
    m.hip = 96 + 3 * s;
    m.neck = 38 + 1.0 * s;
    m.shoulder_width = 43 + 0.8 * s;
    m.arm_length = 61 + 0.8 * (m.height - 172) / 2.8;
    m.upper_arm = 29 + 1.3 * s;
    m.wrist = 16.5 + 0.4 * s;
    m.inseam = 0.465 * m.height;
    m.thigh = 53 + 2.0 * s;
    m.knee = 37 + 0.8 * s;
    m.calf = 36 + 0.8 * s;
    m.ankle = 23 + 0.4 * s;
    sizes.push_back({"men-" + std::to_string(46 + 2 * step), m});
  }
  return sizes;
}

// ---------------------------------------------------------------------------
double ratio_check(const char* name, double value, double height, double low, double high) {
  if (!std::isfinite(value) || value < low * height || value > high * height) {
    std::ostringstream message;
    message << "avatar measurements: " << name << " = " << value
            << " cm is implausible for a height of " << height << " cm (expected " << low * height
            << " to " << high * height << " cm)";
    throw InputError(message.str());
  }
  return value;
}

void validate(const BodyMeasurements& m) {
  if (!std::isfinite(m.height) || m.height < 130 || m.height > 220)
    throw InputError("avatar measurements: height = " + std::to_string(m.height) +
                     " cm is outside the adult range 130 to 220 cm");
  const double H = m.height;
  ratio_check("bust", m.bust, H, 0.40, 0.90);
  ratio_check("underbust", m.underbust, H, 0.35, 0.85);
  ratio_check("waist", m.waist, H, 0.30, 0.90);
  ratio_check("hip", m.hip, H, 0.40, 0.95);
  ratio_check("neck", m.neck, H, 0.15, 0.30);
  ratio_check("shoulder_width", m.shoulder_width, H, 0.18, 0.32);
  ratio_check("arm_length", m.arm_length, H, 0.28, 0.42);
  ratio_check("upper_arm", m.upper_arm, H, 0.11, 0.30);
  ratio_check("wrist", m.wrist, H, 0.07, 0.13);
  ratio_check("inseam", m.inseam, H, 0.38, 0.52);
  ratio_check("thigh", m.thigh, H, 0.25, 0.50);
  ratio_check("knee", m.knee, H, 0.15, 0.32);
  ratio_check("calf", m.calf, H, 0.15, 0.32);
  ratio_check("ankle", m.ankle, H, 0.10, 0.20);
  auto order = [](const char* small, double a, const char* large, double b) {
    if (!(a < b))
      throw InputError(std::string("avatar measurements: ") + small + " (" + std::to_string(a) +
                       " cm) must be smaller than " + large + " (" + std::to_string(b) + " cm)");
  };
  order("underbust", m.underbust, "bust", m.bust);
  order("wrist", m.wrist, "upper_arm", m.upper_arm);
  order("knee", m.knee, "thigh", m.thigh);
  order("calf", m.calf, "thigh", m.thigh);
  order("ankle", m.ankle, "calf", m.calf);
  order("neck", m.neck, "waist", m.waist);
  // Both thighs, side by side, must fit under the hips.
  order("twice the thigh", 2 * m.thigh, "1.35 × the hip", 1.35 * m.hip);
  order("waist", m.waist, "1.25 × the hip", 1.25 * m.hip);
}

void validate(const AvatarPose& pose, const AvatarSettings& settings) {
  if (!(pose.arm_angle_deg >= 20 && pose.arm_angle_deg <= 90))
    throw InputError("avatar pose: arm_angle_deg = " + std::to_string(pose.arm_angle_deg) +
                     " is outside 20 to 90 degrees");
  if (!(pose.leg_spread_deg >= 0 && pose.leg_spread_deg <= 15))
    throw InputError("avatar pose: leg_spread_deg = " + std::to_string(pose.leg_spread_deg) +
                     " is outside 0 to 15 degrees");
  if (!(settings.resolution_m >= 0.003 && settings.resolution_m <= 0.05))
    throw InputError("avatar settings: resolution_m = " + std::to_string(settings.resolution_m) +
                     " m is outside 0.003 to 0.05 m");
  if (settings.smoothing_iterations < 0)
    throw InputError("avatar settings: smoothing_iterations must not be negative");
}

// Closer than this an arm meets the torso just under the armpit (the
// smooth union fuses gaps under about a centimetre, and the surfaces bulge
// towards each other before that): the armpit is found low, and the bust
// with it, up to 4% small at a 12 mm gap, under 1.5% from 20 mm
// (tests/avatar/posed_avatar_test.cpp).
constexpr double kMinArmClearance = 0.020;  // m

void refuse_fused_arms(const BodyMeasurements& m, const AvatarPose& pose, const BodyModel& body) {
  const double gap = body.arm_clearance();
  if (gap >= kMinArmClearance) return;
  std::ostringstream message;
  message << "avatar pose: arm_angle_deg = " << pose.arm_angle_deg
          << " puts the arms against the torso for these measurements (narrowest gap "
          << std::lround(gap * 1000) << " mm)";
  for (double angle = 5 * std::ceil(pose.arm_angle_deg / 5 + 1e-9); angle <= 90; angle += 5) {
    AvatarPose wider = pose;
    wider.arm_angle_deg = angle;
    if (BodyModel(m, wider).arm_clearance() >= kMinArmClearance) {
      message << "; " << angle << " degrees keeps them apart";
      break;
    }
  }
  throw InputError(message.str());
}

// A grid over the body's bounds with two empty layers around it, so the
// surface closes inside the grid, its samples mirrored about x = 0 so the
// left and right halves come out the same.
ScalarGrid grid_around(const BodyModel& body, double cell) {
  ScalarGrid grid;
  grid.cell = cell;
  const Eigen::AlignedBox3d box = body.bounds();
  grid.origin = box.min() - Vector3d::Constant(2 * cell);
  const Vector3d extent = box.sizes() + Vector3d::Constant(4 * cell);
  grid.nx = static_cast<int>(std::ceil(extent.x() / cell)) + 1;
  grid.ny = static_cast<int>(std::ceil(extent.y() / cell)) + 1;
  grid.nz = static_cast<int>(std::ceil(extent.z() / cell)) + 1;
  grid.origin.x() = -0.5 * (grid.nx - 1) * cell;
  grid.values.resize(static_cast<size_t>(grid.nx) * static_cast<size_t>(grid.ny) *
                     static_cast<size_t>(grid.nz));
  return grid;
}

// Samples the field on the grid, coarse to fine: the field on a grid 4
// cells apart first; a coarse cell whose corners are all farther from the
// surface than twice its diagonal (a margin for the field being only about a
// distance) is filled by trilinear interpolation, which keeps the sign; only
// cells near the surface are sampled finely.
void sample_field(const BodyModel& body, ScalarGrid& grid) {
  std::vector<Section> sections(static_cast<size_t>(grid.ny));
  for (int j = 0; j < grid.ny; ++j)
    sections[static_cast<size_t>(j)] = body.section_at(grid.origin.y() + j * grid.cell);
  constexpr int kStep = 4;
  const int cnx = (grid.nx - 1) / kStep + 2, cny = (grid.ny - 1) / kStep + 2,
            cnz = (grid.nz - 1) / kStep + 2;
  auto coarse_index = [&](int i, int j, int k) {
    return static_cast<size_t>(i) +
           static_cast<size_t>(cnx) *
               (static_cast<size_t>(j) + static_cast<size_t>(cny) * static_cast<size_t>(k));
  };
  std::vector<float> coarse(static_cast<size_t>(cnx) * static_cast<size_t>(cny) *
                            static_cast<size_t>(cnz));
  tbb::parallel_for(0, cnz, [&](int k) {
    for (int j = 0; j < cny; ++j) {
      const Section section = body.section_at(grid.origin.y() + kStep * j * grid.cell);
      for (int i = 0; i < cnx; ++i)
        coarse[coarse_index(i, j, k)] = static_cast<float>(
            body.value(grid.origin + kStep * grid.cell * Vector3d(i, j, k), section));
    }
  });
  const double far = 2.0 * std::sqrt(3.0) * kStep * grid.cell;
  std::vector<char> near(coarse.size(), 0);
  for (int k = 0; k + 1 < cnz; ++k)
    for (int j = 0; j + 1 < cny; ++j)
      for (int i = 0; i + 1 < cnx; ++i) {
        bool all_far = true;
        for (int c = 0; c < 8 && all_far; ++c)
          all_far =
              std::abs(coarse[coarse_index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))]) >
              far;
        near[coarse_index(i, j, k)] = all_far ? 0 : 1;
      }
  tbb::parallel_for(0, grid.nz, [&](int k) {
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const bool boundary =
            i == 0 || j == 0 || k == 0 || i == grid.nx - 1 || j == grid.ny - 1 || k == grid.nz - 1;
        const int ci = i / kStep, cj = j / kStep, ck = k / kStep;
        double v = 1.0;
        if (boundary) {
          v = 1.0;
        } else if (near[coarse_index(ci, cj, ck)]) {
          v = body.value(grid.origin + grid.cell * Vector3d(i, j, k),
                         sections[static_cast<size_t>(j)]);
        } else {
          const double fx = static_cast<double>(i - ci * kStep) / kStep,
                       fy = static_cast<double>(j - cj * kStep) / kStep,
                       fz = static_cast<double>(k - ck * kStep) / kStep;
          v = 0;
          for (int c = 0; c < 8; ++c)
            v += ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) *
                 (((c >> 2) & 1) ? fz : 1 - fz) *
                 coarse[coarse_index(ci + (c & 1), cj + ((c >> 1) & 1), ck + ((c >> 2) & 1))];
        }
        // A zero sample counts as outside; keep values away from it so no
        // vertex lands exactly on a grid point (no zero-area triangles).
        if (std::abs(v) < 1e-7) v = 1e-7;
        grid.values[static_cast<size_t>(i) +
                    static_cast<size_t>(grid.nx) *
                        (static_cast<size_t>(j) +
                         static_cast<size_t>(grid.ny) * static_cast<size_t>(k))] =
            static_cast<float>(v);
      }
  });
}

// Where two parts of the body nearly touch (the armpits), the grid can open
// a tunnel between them; a body is a sphere-like surface (Euler
// characteristic V − F/2 = 2 for a closed triangle mesh), so a grid shifted
// by a third of a cell is tried when it is not.
TriangleMesh polygonize_body(const BodyModel& body, double cell) {
  ScalarGrid grid = grid_around(body, cell);
  const Vector3d base_origin = grid.origin;
  TriangleMesh mesh;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const double shift = attempt * cell / 3;
    grid.origin = base_origin + Vector3d(0, shift, shift);
    sample_field(body, grid);
    mesh = polygonize(grid);
    keep_largest_component(mesh);
    if (2 * mesh.vertex_count() - mesh.triangle_count() == 4) break;
  }
  return mesh;
}

// Smoothing evens out the triangles; Newton steps along the field's gradient
// (forward differences) put the vertices back on the surface, so girths and
// heights are the model's, not the grid's. Alternating the two leaves no
// trace of the grid's layers: the full smoothing and two Newton steps, then
// a light smoothing (a third) and one step.
void settle_on_surface(TriangleMesh& mesh, const BodyModel& body, const AvatarSettings& settings) {
  const double cell = settings.resolution_m;
  auto project = [&](int steps) {
    tbb::parallel_for(size_t{0}, mesh.positions.size(), [&](size_t v) {
      Vector3d& p = mesh.positions[v];
      const double e = 0.05 * cell;
      auto f = [&](const Vector3d& q) { return body.value(q, body.section_at(q.y())); };
      for (int it = 0; it < steps; ++it) {
        const double value = f(p);
        Vector3d gradient;
        for (int a = 0; a < 3; ++a) gradient[a] = (f(p + e * Vector3d::Unit(a)) - value) / e;
        const double g2 = gradient.squaredNorm();
        if (!(g2 > 1e-6)) break;
        const Vector3d move = (value / g2) * gradient;
        if (move.norm() > 0.5 * cell) break;  // far from the surface: leave it as smoothed
        p -= move;
      }
    });
  };
  taubin_smooth(mesh, settings.smoothing_iterations);
  project(2);
  taubin_smooth(mesh, (settings.smoothing_iterations + 2) / 3);
  project(1);
}

// Feet at y = 0 and the top of the head at the measured height less the
// soles' lift exactly (the grid and the smoothing move them by under a
// millimetre or two), the box centred on x = z = 0; the joints move with
// the mesh.
void stand_in_frame(Avatar& avatar, const BodyModel& body, double height_m) {
  const Eigen::AlignedBox3d b = mesh_bounds(avatar.mesh);
  const double y_scale = (height_m - body.sole_lift()) / b.sizes().y();
  const Vector3d centre = b.center();
  auto place = [&](const Vector3d& p) {
    return Vector3d(p.x() - centre.x(), (p.y() - b.min().y()) * y_scale, p.z() - centre.z());
  };
  for (Vector3d& p : avatar.mesh.positions) p = place(p);
  for (const auto& [name, joint] : body.joints()) avatar.joints[name] = place(joint);
  avatar.mesh.normals = vertex_normals(avatar.mesh);
}

}  // namespace

std::span<const AvatarSize> avatar_sizes() {
  static const std::vector<AvatarSize> sizes = build_sizes();
  return sizes;
}

const AvatarSize& avatar_size(std::string_view name) {
  for (const AvatarSize& size : avatar_sizes())
    if (size.name == name) return size;
  std::string names;
  for (const AvatarSize& size : avatar_sizes()) names += (names.empty() ? "" : ", ") + size.name;
  throw InputError("unknown avatar size \"" + std::string(name) + "\"; the sizes are " + names);
}

Avatar make_posed_avatar(const BodyMeasurements& m, const AvatarPose& pose,
                         const AvatarSettings& settings) {
  validate(m);
  validate(pose, settings);
  const BodyModel body(m, pose);
  refuse_fused_arms(m, pose, body);
  Avatar avatar;
  avatar.arm_clearance_m = body.arm_clearance();
  avatar.mesh = polygonize_body(body, settings.resolution_m);
  settle_on_surface(avatar.mesh, body, settings);
  stand_in_frame(avatar, body, m.height / 100);
  return avatar;
}

TriangleMesh make_avatar(const BodyMeasurements& m, const AvatarSettings& settings) {
  return make_posed_avatar(m, AvatarPose{}, settings).mesh;
}

}  // namespace toile
