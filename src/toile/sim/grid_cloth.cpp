#include "toile/sim/grid_cloth.hpp"

namespace toile {

ClothModel make_grid_cloth(const GridClothSpec& spec) {
  const double du = spec.width / (spec.columns - 1);
  const double dv = spec.height / (spec.rows - 1);
  const auto index = [&](int column, int row) { return row * spec.columns + column; };

  ClothModel model;
  for (int row = 0; row < spec.rows; ++row) {
    for (int column = 0; column < spec.columns; ++column) {
      model.positions.push_back(spec.origin + column * du * spec.u_axis + row * dv * spec.v_axis);
      model.uv_cm.emplace_back(100.0 * column * du, 100.0 * row * dv);
      model.piece.push_back(spec.piece);
    }
  }
  const auto add = [&](int a, int b, SpringKind kind) {
    model.springs.push_back(make_spring(model, a, b, kind));
  };
  for (int row = 0; row < spec.rows; ++row) {
    for (int column = 0; column < spec.columns; ++column) {
      const int here = index(column, row);
      const bool right = column + 1 < spec.columns, up = row + 1 < spec.rows;
      if (right) add(here, index(column + 1, row), SpringKind::kStructural);
      if (up) add(here, index(column, row + 1), SpringKind::kStructural);
      if (right && up) {
        add(here, index(column + 1, row + 1), SpringKind::kShear);
        add(index(column + 1, row), index(column, row + 1), SpringKind::kShear);
        model.triangles.push_back(
            make_triangle(model, here, index(column + 1, row), index(column + 1, row + 1)));
        model.triangles.push_back(
            make_triangle(model, here, index(column + 1, row + 1), index(column, row + 1)));
      }
      if (column + 2 < spec.columns) add(here, index(column + 2, row), SpringKind::kBending);
      if (row + 2 < spec.rows) add(here, index(column, row + 2), SpringKind::kBending);
    }
  }
  return model;
}

int append_piece(ClothModel& model, const ClothModel& piece) {
  const int offset = model.particle_count();
  model.positions.insert(model.positions.end(), piece.positions.begin(), piece.positions.end());
  model.uv_cm.insert(model.uv_cm.end(), piece.uv_cm.begin(), piece.uv_cm.end());
  model.piece.insert(model.piece.end(), piece.piece.begin(), piece.piece.end());
  for (Spring s : piece.springs) {
    s.a += offset;
    s.b += offset;
    model.springs.push_back(s);
  }
  for (Triangle t : piece.triangles) {
    for (int& v : t.v) v += offset;
    model.triangles.push_back(t);
  }
  for (int f : piece.fixed) model.fixed.push_back(f + offset);
  for (ConstraintTarget c : piece.constraints) {
    c.particle += offset;
    model.constraints.push_back(c);
  }
  for (SeamPair s : piece.seams) model.seams.push_back({s.a + offset, s.b + offset, s.seam});
  return offset;
}

}  // namespace toile
