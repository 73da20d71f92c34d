#include "toile/pattern/garment.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "toile/error.hpp"
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/discretize.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

double max_chord_error_to_circle(const std::vector<Vec2>& pts, const Vec2& centre, double r) {
  double worst = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const Vec2 mid = 0.5 * (pts[k] + pts[k - 1]);
    worst = std::max(worst, std::abs((mid - centre).norm() - r));
  }
  return worst;
}

TEST(Garment, CurvesAreFlattenedWithinTheTolerance) {
  // A quarter circle from (1, 0) to (0, 1), counter-clockwise (sweep), r = 1 m.
  const auto arc = flatten_arc({100, 0}, {0, 100}, 100, false, true, 0.05);
  EXPECT_NEAR((arc.back() - Vec2(0, 100)).norm(), 0, 1e-9);
  EXPECT_LE(max_chord_error_to_circle(arc, {0, 0}, 100), 0.05 + 1e-9);
  for (const Vec2& p : arc) EXPECT_NEAR(p.norm(), 100, 1e-9);  // on the circle, around the origin
  // The other sweep bulges the other way: centre at (100, 100).
  const auto other = flatten_arc({100, 0}, {0, 100}, 100, false, false, 0.05);
  for (const Vec2& p : other) EXPECT_NEAR((p - Vec2(100, 100)).norm(), 100, 1e-9);
  // A quadratic's midpoint is (p0 + 2c + p2) / 4 = (10, 5): the polyline
  // passes within the tolerance of it, and ends on p2.
  std::vector<Vec2> q{{0, 0}};
  for (const Vec2& v : flatten_quadratic({0, 0}, {10, 10}, {20, 0}, 0.01)) q.push_back(v);
  EXPECT_EQ(q.back(), Vec2(20, 0));
  double nearest = 1e9;
  for (std::size_t k = 1; k < q.size(); ++k) {
    const Vec2 d = q[k] - q[k - 1];
    const double t = std::clamp((Vec2(10, 5) - q[k - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    nearest = std::min(nearest, (q[k - 1] + t * d - Vec2(10, 5)).norm());
  }
  EXPECT_LE(nearest, 0.01);
}

// A curve through a point at infinity (a corrupt file's control point)
// flattens to the segment cap, not to undefined behaviour (UBSan: the
// segment count was an infinite double cast to int; fuzz_garmentcode).
TEST(Curves, AControlPointAtInfinityGivesTheSegmentCap) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(flatten_quadratic({0, 0}, {inf, 1}, {20, 0}, 0.01).size(), 4096u);
  EXPECT_EQ(flatten_cubic({0, 0}, {1e308, 1e308}, {-1e308, 1e308}, {20, 0}, 0.01).size(), 4096u);
  EXPECT_LE(flatten_arc({0, 0}, {20, 0}, inf, false, true, 0.01).size(), 4096u);
}

TEST(Garment, SpansAndSeamsAreMeasuredAlongTheOutline) {
  Piece p;
  p.name = "sq";
  p.outline = {{0, 0}, {10, 0}, {10, 20}, {0, 20}};
  EXPECT_DOUBLE_EQ(span_length(p, {1, 3}), 30.0);  // right side then top
  EXPECT_DOUBLE_EQ(span_length(p, {3, 1}), 30.0);  // left side then bottom, wrapping
  EXPECT_DOUBLE_EQ(span_length(p, {2, 2}), 60.0);  // the whole loop
  EXPECT_DOUBLE_EQ(outline_area(p.outline), 200.0);
  Garment g;
  g.name = "g";
  g.pieces = {p};
  g.seams = {{"bad", {"sq", {0, 1}}, {"sq", {1, 2}}, false}};  // 10 vs 20 cm
  EXPECT_THROW(validate_garment(g), InputError);
  g.seams = {{"ok", {"sq", {1, 2}}, {"sq", {3, 0}}, false}};
  EXPECT_NO_THROW(validate_garment(g));
  g.pieces[0].outline = {{0, 0}, {0, 20}, {10, 20}, {10, 0}};  // clockwise
  EXPECT_THROW(validate_garment(g), InputError);
}

TEST(Garment, GridPieceDesignSelectsGridPointsInTurn) {
  // An L shape selected clockwise on a 2 cm grid, closing on the first point.
  const Piece p =
      grid_piece("l", 2.0, {{0, 0}, {0, 10}, {5, 10}, {5, 5}, {10, 5}, {10, 0}, {0, 0}});
  ASSERT_EQ(p.outline.size(), 6u);
  EXPECT_GT(outline_area(p.outline), 0);  // turned counter-clockwise
  EXPECT_DOUBLE_EQ(outline_area(p.outline), 20.0 * 10.0 + 10.0 * 10.0);
  EXPECT_EQ(p.edges.size(), 6u);
  EXPECT_DOUBLE_EQ(span_length(p, p.edges[0].span) + span_length(p, p.edges[1].span) +
                       span_length(p, p.edges[2].span) + span_length(p, p.edges[3].span) +
                       span_length(p, p.edges[4].span) + span_length(p, p.edges[5].span),
                   80.0);
  EXPECT_THROW(grid_piece("x", 2.0, {{0, 0}, {1, 1}, {0, 0}}), InputError);
  EXPECT_THROW(grid_piece("x", 0.0, {{0, 0}, {1, 0}, {0, 1}}), InputError);
}

TEST(SampleGarments, AllValidateWithMatchingSeamsAndDiscretise) {
  for (const std::string& name : sample_garment_names()) {
    const Garment g = make_sample_garment(name);
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(validate_garment(g, std::numeric_limits<double>::infinity()));
    // Every seam's sides match, but a bodice's side seams above the waist's
    // notch: there the front is longer by its bust length (the dress 4 cm,
    // the T-shirt 3), eased into the back.
    for (const Seam& seam : g.seams) {
      SCOPED_TRACE(seam.name);
      const SeamCheck c = check_seam(g, seam);
      const bool bodice_side = name != "straight_skirt" && name != "aline_skirt" &&
                               seam.name.find("_side_top-") != std::string::npos;
      const double ease = !bodice_side ? 0.0 : name == "sleeveless_dress" ? 4.0 : 3.0;
      EXPECT_NEAR(c.length_a_cm - c.length_b_cm, ease, 0.5);
    }
    EXPECT_FALSE(g.constraints.empty());
    for (const Piece& p : g.pieces) {
      EXPECT_TRUE(p.arrangement.has_value());
      const PieceMesh mesh = discretize_piece(p, 2.0);
      EXPECT_NEAR(mesh_area(mesh), outline_area(p.outline), 0.03 * outline_area(p.outline));
    }
  }
  // Sizes against the measurements: the straight skirt's hip is the hip
  // girth plus 4 cm of ease, over two pieces.
  const Garment skirt = make_sample_garment("straight_skirt");
  double hip_width = 0;
  for (const Vec2& v : skirt.pieces[0].outline) hip_width = std::max(hip_width, v.x());
  EXPECT_DOUBLE_EQ(2 * hip_width, 96.0 + 4.0);
  const Garment shirt = make_sample_garment("tshirt");
  EXPECT_EQ(shirt.pieces.size(), 4u);
  EXPECT_EQ(shirt.seams.size(), 12u);
  EXPECT_THROW(make_sample_garment("kimono"), InputError);
}

TEST(SampleGarments, ShippedFilesAreTheDrafts) {
  // data/garments/ is written by `toile pattern samples`; it must not drift
  // from the drafting code.
  const std::filesystem::path dir = std::filesystem::path(TOILE_SOURCE_DIR) / "data/garments";
  for (const std::string& name : sample_garment_names()) {
    SCOPED_TRACE(name);
    const Garment draft = make_sample_garment(name);
    const Pattern json = load_pattern_json(dir / (name + ".json"));
    ASSERT_EQ(json.garments.size(), 1u);
    EXPECT_EQ(json.garments[0], draft);
    const ClothFile cloth = load_cloth(dir / (name + ".cloth"));
    ASSERT_EQ(cloth.garments.size(), 1u);
    EXPECT_EQ(cloth.garments[0], garment_to_cloth(draft, cloth.grid_cm));
  }
}

}  // namespace
}  // namespace toile
