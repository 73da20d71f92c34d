#include "toile/sim/garment_cloth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <Eigen/Geometry>

#include "toile/geometry/polygon.hpp"
#include "toile/pattern/discretize.hpp"

namespace toile {
namespace {

double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// A dart whose wedge is narrower than the grid is bridged by the piece's
// mesh (discretize.hpp: a grid point stands for one outline point, so the
// two legs near the apex share cells), and sewing its legs together would
// only crush the triangles across it. So every spring of the piece that
// crosses the wedge gets the rest length it has with the dart closed: its
// end on leg b's side turned about the apex by the closing angle. The mesh
// then closes the dart by itself, into the cone a sewn dart makes. A spring
// the closed dart shortens to under a quarter of the grid joins two
// particles it brings together (sew_dart pairs them) and is left out: its
// relative stretch would measure fractions of a millimetre.
void close_darts_across_the_mesh(const Piece& piece, const std::vector<Seam>& seams, double grid_cm,
                                 std::size_t first_spring, ClothModel& model) {
  std::vector<char> dropped(model.springs.size(), 0);
  for (const Seam& seam : seams) {
    const std::optional<Dart> dart = dart_of(piece, seam);
    if (!dart) continue;
    const Vec2 leg_a = dart->leg_a.back() - dart->apex(), leg_b = dart->leg_b.back() - dart->apex();
    const Vec2 bisector = leg_a.normalized() + leg_b.normalized();
    if (bisector.norm() < 1e-9) continue;  // legs opposite: no wedge
    const double side_b = cross2(bisector, leg_b);
    const std::vector<Vec2> wedge = dart->wedge();
    const Eigen::Rotation2D<double> close(dart->closing_angle());
    for (std::size_t k = first_spring; k < model.springs.size(); ++k) {
      Spring& spring = model.springs[k];
      const Vec2 p = model.uv_cm[static_cast<std::size_t>(spring.a)] - dart->apex();
      const Vec2 q = model.uv_cm[static_cast<std::size_t>(spring.b)] - dart->apex();
      const double sp = cross2(bisector, p), sq = cross2(bisector, q);
      if (sp * sq >= 0) continue;  // both on one side of the dart's middle
      // Where it crosses the middle line: inside the wedge, or beyond the
      // apex (through cloth the dart does not take in)?
      const Vec2 crossing = p + (q - p) * (sp / (sp - sq));
      if (!geometry::polygon_contains(wedge, crossing + dart->apex())) continue;
      const bool p_on_b = sp * side_b > 0;
      const double closed_cm = (close * (p_on_b ? p : q) - (p_on_b ? q : p)).norm();
      spring.rest_length = 0.01 * closed_cm;
      if (closed_cm < 0.25 * grid_cm) dropped[k] = 1;
    }
  }
  std::size_t next = first_spring;
  for (std::size_t k = first_spring; k < model.springs.size(); ++k)
    if (!dropped[k]) model.springs[next++] = model.springs[k];
  model.springs.resize(next);
}

// Distance (cm) from p to a polyline and the arc length of its nearest point.
std::pair<double, double> to_polyline(const std::vector<Vec2>& line, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity(), at = 0.0, arc = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 d = line[k + 1] - line[k];
    const double t = std::clamp((p - line[k]).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    const double dist = (line[k] + t * d - p).norm();
    if (dist < best) best = dist, at = arc + t * d.norm();
    arc += d.norm();
  }
  return {best, at};
}

// A dart sewn by where its particles lie with the dart closed, not by their
// shares of the legs' lengths (a leg may lack its end particle to a nearby
// corner, and the bridged part has its particles where the cells put them):
// each particle of the piece within a quarter spacing of a leg is on that
// leg; leg b's, turned closed about the apex, pair with leg a's nearest
// when that is mutual and within a quarter spacing, and otherwise slide on
// leg a's line (from the apex through its particles).
void sew_dart(const Dart& dart, int seam, int first, const PieceMesh& mesh, double grid_cm,
              ClothModel& model) {
  const double near = 0.25 * grid_cm;
  std::vector<std::pair<double, int>> on_a, on_b;  // (arc from the apex, particle)
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec2& uv = mesh.positions[i];
    if ((uv - dart.apex()).norm() < 1e-9) continue;  // the apex: shared by both legs
    const auto [da, sa] = to_polyline(dart.leg_a, uv);
    const auto [db, sb] = to_polyline(dart.leg_b, uv);
    const int particle = first + static_cast<int>(i);
    if (std::min(da, db) >= near) continue;
    if (da <= db)
      on_a.emplace_back(sa, particle);
    else
      on_b.emplace_back(sb, particle);
  }
  if (on_a.empty() || on_b.empty()) return;
  std::sort(on_a.begin(), on_a.end());
  const Eigen::Rotation2D<double> close(dart.closing_angle());
  const auto closed = [&](int particle) {
    return Vec2(dart.apex() +
                close * (model.uv_cm[static_cast<std::size_t>(particle)] - dart.apex()));
  };
  const auto uv = [&](int particle) { return model.uv_cm[static_cast<std::size_t>(particle)]; };
  const auto nearest_a = [&](const Vec2& p) {
    int best = on_a.front().second;
    for (const auto& [s, a] : on_a)
      if ((uv(a) - p).norm() < (uv(best) - p).norm()) best = a;
    return best;
  };
  const auto nearest_b = [&](const Vec2& p) {
    int best = on_b.front().second;
    for (const auto& [s, b] : on_b)
      if ((closed(b) - p).norm() < (closed(best) - p).norm()) best = b;
    return best;
  };
  // Leg a's line: the apex's particle, if the mesh has one, then leg a's.
  std::vector<int> line;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if ((mesh.positions[i] - dart.apex()).norm() < 1e-9)
      line.push_back(first + static_cast<int>(i));
  for (const auto& [s, a] : on_a) line.push_back(a);
  for (const auto& [s, b] : on_b) {
    const Vec2 p = closed(b);
    const int a = nearest_a(p);
    if ((uv(a) - p).norm() < near && nearest_b(uv(a)) == b) {
      model.seams.push_back({a, b, seam});
      continue;
    }
    // On leg a's line, between the two particles nearest its place there.
    double best = std::numeric_limits<double>::infinity();
    SeamSlider slider{b, line.front(), line.front(), 0.0, seam, true};
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Vec2 from = uv(line[k]), d = uv(line[k + 1]) - from;
      const double t = std::clamp((p - from).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      const double dist = (from + t * d - p).norm();
      if (dist < best) best = dist, slider = {b, line[k], line[k + 1], t, seam, true};
    }
    if (slider.a != slider.b) model.sliders.push_back(slider);
  }
}

}  // namespace

ClothModel garment_cloth(const Garment& garment, double grid_cm, const PiecePlacement& place) {
  ClothModel model;
  std::map<std::string, std::pair<int, PieceMesh>> pieces;  // first particle, mesh
  for (std::size_t k = 0; k < garment.pieces.size(); ++k) {
    const Piece& piece = garment.pieces[k];
    PieceMesh mesh = discretize_piece(piece, grid_cm, dart_wedges(garment, piece, grid_cm));
    const int first = model.particle_count();
    for (const Vec2& p : mesh.positions) {
      model.positions.push_back(place(piece, p));
      model.uv_cm.push_back(p);
      model.piece.push_back(static_cast<int>(k));
    }
    const std::size_t first_spring = model.springs.size();
    for (const auto& s : mesh.springs) {
      model.springs.push_back(make_spring(model, first + s.a, first + s.b, s.kind));
    }
    close_darts_across_the_mesh(piece, garment.seams, grid_cm, first_spring, model);
    for (const auto& t : mesh.triangles) {
      model.triangles.push_back(make_triangle(model, first + t[0], first + t[1], first + t[2]));
    }
    pieces.emplace(piece.name, std::make_pair(first, std::move(mesh)));
  }
  for (std::size_t k = 0; k < garment.seams.size(); ++k) {
    const Seam& seam = garment.seams[k];
    const Piece& a = *garment.find_piece(seam.a.piece);
    const Piece& b = *garment.find_piece(seam.b.piece);
    const auto& [first_a, mesh_a] = pieces.at(a.name);
    const auto& [first_b, mesh_b] = pieces.at(b.name);
    if (const std::optional<Dart> dart = dart_of(a, seam)) {
      sew_dart(*dart, static_cast<int>(k), first_a, mesh_a, grid_cm, model);
      continue;
    }
    const std::vector<int> side_a = span_particles(mesh_a, a, seam.a.span);
    const std::vector<int> side_b = span_particles(mesh_b, b, seam.b.span);
    const auto pairs = pair_seam(mesh_a, side_a, mesh_b, side_b, seam.same_direction);
    for (const auto& [pa, pb] : pairs) {
      if (first_a + pa != first_b + pb)
        model.seams.push_back({first_a + pa, first_b + pb, static_cast<int>(k)});
    }
    for (const SeamSlide& s :
         slide_unpaired(mesh_a, side_a, mesh_b, side_b, seam.same_direction, pairs)) {
      const int own = s.on_side_a ? first_a : first_b, other = s.on_side_a ? first_b : first_a;
      const SeamSlider slider{own + s.particle,    other + s.from, other + s.to, s.t,
                              static_cast<int>(k), s.pulls};
      if (slider.particle != slider.a && slider.particle != slider.b) {
        model.sliders.push_back(slider);
      }
    }
  }
  return model;
}

Eigen::Vector3d cylinder_placement(const Piece& piece, const Vec2& point_cm) {
  double x0 = piece.outline[0].x(), x1 = x0;
  for (const Vec2& v : piece.outline) {
    x0 = std::min(x0, v.x());
    x1 = std::max(x1, v.x());
  }
  const double radius = piece.arrangement && piece.arrangement->wrap_radius_cm > 0
                            ? piece.arrangement->wrap_radius_cm
                            : 20.0;
  const double angle = (point_cm.x() - 0.5 * (x0 + x1)) / radius;
  // Seen from outside, a front piece's +x runs to the body's left (+x); a
  // back piece's +x to the body's right.
  const double facing = piece.side == PieceSide::kFront ? 1.0 : -1.0;
  Eigen::Vector3d p(facing * radius * std::sin(angle), point_cm.y(),
                    facing * radius * std::cos(angle));
  if (piece.arrangement) p += piece.arrangement->offset_cm;
  return 0.01 * p;  // cm → m
}

}  // namespace toile
