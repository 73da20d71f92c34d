#include "toile/sim/garment_cloth.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "toile/pattern/discretize.hpp"

namespace toile {

ClothModel garment_cloth(const Garment& garment, double grid_cm, const PiecePlacement& place) {
  ClothModel model;
  std::map<std::string, std::pair<int, PieceMesh>> pieces;  // first particle, mesh
  for (std::size_t k = 0; k < garment.pieces.size(); ++k) {
    const Piece& piece = garment.pieces[k];
    PieceMesh mesh = discretize_piece(piece, grid_cm);
    const int first = model.particle_count();
    for (const Vec2& p : mesh.positions) {
      model.positions.push_back(place(piece, p));
      model.uv_cm.push_back(p);
      model.piece.push_back(static_cast<int>(k));
    }
    for (const auto& s : mesh.springs) {
      model.springs.push_back(make_spring(model, first + s.a, first + s.b, s.kind));
    }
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
