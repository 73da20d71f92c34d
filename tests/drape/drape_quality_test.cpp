// The drape's verdict (issue 15): a whole cloth passes; the same cloth with
// a hole, a torn edge, an open seam, a collapsed triangle, a sleeve off its
// arm or a particle under the floor fails, each for its reason; and the
// openings the sample garments' patterns leave, counted from the patterns
// alone, are the ones a tailor sees.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "drape/default_avatar.hpp"
#include "toile/drape/body.hpp"
#include "toile/drape/drape_quality.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/garment_cloth.hpp"
#include "toile/sim/sewing.hpp"

namespace toile {
namespace {

Piece rectangle(const std::string& name, double width, double height, PieceSide side) {
  Piece p;
  p.name = name;
  p.side = side;
  p.outline = {{0, 0}, {width, 0}, {width, height}, {0, height}};
  p.edges = {{"hem", {0, 1}}, {"right", {1, 2}}, {"top", {2, 3}}, {"left", {3, 0}}};
  return p;
}

// A tube of two 20 × 30 cm rectangles sewn at both sides, its front
// `front_height` tall (taller: its sides are gathered onto the back's).
Garment tube(double front_height = 30.0) {
  Garment g;
  g.name = "tube";
  g.pieces = {rectangle("front", 20, front_height, PieceSide::kFront),
              rectangle("back", 20, 30, PieceSide::kBack)};
  g.seams = {{"right", {"front", {1, 2}}, {"back", {3, 0}}, false},
             {"left", {"front", {3, 0}}, {"back", {1, 2}}, false}};
  return g;
}

// The tube sewn shut: its pieces placed where a sewn tube lies (a flat
// envelope, the front over the back, their sides meeting), then merged.
ClothModel sewn_tube(const Garment& g) {
  const PiecePlacement flat = [&](const Piece& piece, const Vec2& p) {
    const double height = piece.outline[2].y();
    const double y = 30.0 * p.y() / height;  // a gathered side lies along the back's
    return piece.side == PieceSide::kFront ? Eigen::Vector3d(0.01 * p.x(), 0.01 * y, 0.0)
                                           : Eigen::Vector3d(0.2 - 0.01 * p.x(), 0.01 * y, 0.0);
  };
  ClothModel model = garment_cloth(g, 2.0, flat);
  for (const SeamPair& s : model.seams)
    model.positions[static_cast<std::size_t>(s.b)] = model.positions[static_cast<std::size_t>(s.a)];
  for (const SeamSlider& s : model.sliders) {
    if (s.pulls)
      model.positions[static_cast<std::size_t>(s.particle)] = slider_target(model.positions, s);
  }
  return merge_sewn_pieces(model).model;
}

// A body far below the tube, so nothing of it is under the floor, and no
// limbs: the tube's pieces are torso pieces.
DrapeQuality measure(const Garment& g, const ClothModel& cloth) {
  DrapeBody body = test::default_avatar();
  for (Eigen::Vector3d& p : body.mesh.positions) p.y() -= 3.0;
  for (auto& [name, p] : body.landmarks.points) p.y() -= 3.0;
  return measure_drape_quality(g, cloth, 2.0, body,
                               std::vector<BodyPart>(g.pieces.size(), BodyPart::kTorso));
}

RunMeasures good_run() {
  RunMeasures run;
  run.sewn = run.at_rest = true;
  run.seam_gap_mm = 0.1;
  run.strain_max = 0.2;
  run.strain_p99 = 0.05;
  run.settle_steps = 100;
  return run;
}

bool says(const DrapeVerdict& v, const std::string& part) {
  return std::any_of(v.reasons.begin(), v.reasons.end(),
                     [&](const std::string& r) { return r.find(part) != std::string::npos; });
}

TEST(DrapeQuality, AWholeTubePasses) {
  const Garment g = tube();
  const DrapeQuality q = measure(g, sewn_tube(g));
  EXPECT_EQ(q.pattern_openings, 2);  // its top and its hem
  EXPECT_EQ(q.boundary_loops, 2);
  EXPECT_EQ(q.holes(), 0);
  EXPECT_EQ(q.uncovered_patches, 0);
  EXPECT_NEAR(q.pattern_free_edge_cm, 80.0, 1e-9);
  EXPECT_NEAR(q.free_edge_cm, 80.0, 1e-6);
  EXPECT_FALSE(q.torn_edges());
  EXPECT_LT(q.seam_gap_after_merge_mm, 1e-6);
  EXPECT_EQ(q.degenerate_triangles, 0);
  const DrapeVerdict v = judge_drape(good_run(), q);
  EXPECT_TRUE(v.ok) << (v.reasons.empty() ? "" : v.reasons.front());
}

TEST(DrapeQuality, AGatheredTubeIsSewnWholeToo) {
  // 45 cm gathered onto 30 at each side: every particle of the front's
  // sides joins the back's, so the mesh is closed along the seams.
  const Garment g = tube(45.0);
  const DrapeQuality q = measure(g, sewn_tube(g));
  EXPECT_EQ(q.boundary_loops, 2);
  EXPECT_EQ(q.non_manifold_edges, 0);
  EXPECT_LT(q.seam_gap_after_merge_mm, 1e-6);
  EXPECT_TRUE(judge_drape(good_run(), q).ok);
}

TEST(DrapeQuality, AHoleInsideAPieceIsFound) {
  const Garment g = tube();
  ClothModel cloth = sewn_tube(g);
  // A triangle in the middle of the front: its centre nearest (10, 15) cm.
  const auto middle = std::min_element(
      cloth.triangles.begin(), cloth.triangles.end(), [](const Triangle& a, const Triangle& b) {
        const auto centre = [](const Triangle& t) {
          return (t.uv_cm[0] + t.uv_cm[1] + t.uv_cm[2]) / 3.0;
        };
        return a.piece != 0 ? false
               : b.piece != 0
                   ? true
                   : (centre(a) - Vec2(10, 15)).norm() < (centre(b) - Vec2(10, 15)).norm();
      });
  cloth.triangles.erase(middle);
  const DrapeQuality q = measure(g, cloth);
  EXPECT_EQ(q.boundary_loops, 3);
  EXPECT_EQ(q.uncovered_patches, 1);
  EXPECT_EQ(q.holes(), 1);
  const DrapeVerdict v = judge_drape(good_run(), q);
  EXPECT_FALSE(v.ok);
  EXPECT_TRUE(says(v, "1 hole: the cloth has 3 boundary loops where the pattern leaves 2"));
  EXPECT_TRUE(says(v, "1 hole inside the pieces"));
}

TEST(DrapeQuality, ATriangleLostAlongAnEdgeTearsIt) {
  const Garment g = tube();
  ClothModel cloth = sewn_tube(g);
  // A front triangle on its hem (y = 0), away from the seams.
  const auto on_hem =
      std::find_if(cloth.triangles.begin(), cloth.triangles.end(), [](const Triangle& t) {
        int low = 0;
        for (const Vec2& uv : t.uv_cm) low += uv.y() < 1e-9 && uv.x() > 6 && uv.x() < 14;
        return t.piece == 0 && low == 2;
      });
  ASSERT_NE(on_hem, cloth.triangles.end());
  cloth.triangles.erase(on_hem);
  const DrapeQuality q = measure(g, cloth);
  EXPECT_EQ(q.boundary_loops, 2) << "the hem's loop is only longer";
  EXPECT_TRUE(q.torn_edges()) << q.free_edge_cm;
  EXPECT_TRUE(says(judge_drape(good_run(), q), "torn edges"));
}

TEST(DrapeQuality, ASeamThatDidNotJoinIsOpen) {
  const Garment g = tube();
  const PiecePlacement flat = [](const Piece& piece, const Vec2& p) {
    return piece.side == PieceSide::kFront
               ? Eigen::Vector3d(0.01 * p.x(), 0.01 * p.y(), 0.002)
               : Eigen::Vector3d(0.2 - 0.01 * p.x(), 0.01 * p.y(), -0.002);
  };
  ClothModel model = garment_cloth(g, 2.0, flat);
  // The left seam is never sewn: its pairs go, its sides stay 4 mm apart.
  std::erase_if(model.seams, [](const SeamPair& s) { return s.seam == 1; });
  std::erase_if(model.sliders, [](const SeamSlider& s) { return s.seam == 1; });
  for (const SeamPair& s : model.seams)
    model.positions[static_cast<std::size_t>(s.b)] = model.positions[static_cast<std::size_t>(s.a)];
  const DrapeQuality q = measure(g, merge_sewn_pieces(model).model);
  EXPECT_NEAR(q.seam_gap_after_merge_mm, 4.0, 0.01);
  EXPECT_EQ(q.widest_seam_after_merge, "left");
  EXPECT_EQ(q.boundary_loops, 1) << "top, hem and the open seam are one loop";
  const DrapeVerdict v = judge_drape(good_run(), q);
  EXPECT_TRUE(says(v, "seam left is open by 4.0 mm after the merge"));
  EXPECT_TRUE(says(v, "openings closed"));
}

TEST(DrapeQuality, CollapsedTrianglesAndParticlesBelowTheFloorFail) {
  const Garment g = tube();
  ClothModel cloth = sewn_tube(g);
  const Triangle& t = cloth.triangles[cloth.triangles.size() / 2];
  cloth.positions[static_cast<std::size_t>(t.v[1])] =
      cloth.positions[static_cast<std::size_t>(t.v[0])];
  DrapeQuality q = measure(g, cloth);
  EXPECT_GE(q.degenerate_triangles, 1);
  EXPECT_TRUE(says(judge_drape(good_run(), q), "collapsed"));
  // The body's feet at y = 0 and the tube from 0 to 0.3 m: a particle 5 cm
  // under the feet is under the floor.
  ClothModel low = sewn_tube(g);
  low.positions[0].y() = -0.05;
  q = measure_drape_quality(g, low, 2.0, test::default_avatar(),
                            std::vector<BodyPart>(2, BodyPart::kTorso));
  EXPECT_EQ(q.particles_below_floor, 1);
  EXPECT_TRUE(says(judge_drape(good_run(), q), "below the floor"));
}

// A sleeve: a 40 × 30 cm piece wrapped round the avatar's left upper arm (over 18 cm of it),
// then the same piece laid flat beside the arm.
TEST(DrapeQuality, ASleeveMustGoRoundItsArm) {
  Garment g;
  g.name = "sleeve";
  g.pieces = {rectangle("left_sleeve", 40, 30, PieceSide::kFront)};
  const BodySkeleton skeleton = body_skeleton(test::default_avatar().landmarks);
  const BodyChain& arm = skeleton.chain(BodyPart::kLeftArm);
  const Eigen::Vector3d axis = (arm.joints[1] - arm.joints[0]).normalized();
  const Eigen::Vector3d up =
      (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(axis) * axis).normalized();
  const Eigen::Vector3d side = axis.cross(up);
  const auto wrapped = [&](const Piece&, const Vec2& p) {
    const double angle = 0.01 * p.x() / 0.064;  // 40 cm round a 6.4 cm radius
    return Eigen::Vector3d(arm.joints[0] + 0.006 * p.y() * axis +
                           0.064 * (std::cos(angle) * up + std::sin(angle) * side));
  };
  const auto beside = [&](const Piece&, const Vec2& p) {
    return Eigen::Vector3d(arm.joints[0] + 0.006 * p.y() * axis + 0.12 * side +
                           0.01 * (p.x() - 20) * up);
  };
  const std::vector<BodyPart> parts = {BodyPart::kLeftArm};
  const DrapeQuality round =
      measure_drape_quality(g, garment_cloth(g, 2.0, wrapped), 2.0, test::default_avatar(), parts);
  ASSERT_EQ(round.limbs.size(), 1u);
  EXPECT_GE(round.limbs[0].coverage, 0.9);
  const DrapeQuality off =
      measure_drape_quality(g, garment_cloth(g, 2.0, beside), 2.0, test::default_avatar(), parts);
  ASSERT_EQ(off.limbs.size(), 1u);
  EXPECT_LT(off.limbs[0].coverage, 0.5);
  const DrapeVerdict v = judge_drape(good_run(), off);
  EXPECT_TRUE(says(v, "the left_arm's pieces (left_sleeve) go round"))
      << (v.reasons.empty() ? "" : v.reasons.front());
}

TEST(DrapeQuality, TheRunsOwnMeasuresAreJudgedAtTheirLimits) {
  const Garment g = tube();
  const DrapeQuality q = measure(g, sewn_tube(g));
  RunMeasures run = good_run();
  run.strain_p99 = 0.10;  // at the limit is over it
  EXPECT_TRUE(says(judge_drape(run, q), "strain p99 0.100 is over the limit 0.10"));
  run = good_run();
  run.strain_max = 0.5;
  EXPECT_TRUE(says(judge_drape(run, q), "strain max 0.50"));
  run = good_run();
  run.seam_gap_mm = 1.0;
  EXPECT_TRUE(says(judge_drape(run, q), "the seams did not close"));
  run = good_run();
  run.penetrating_particles = 1;
  EXPECT_TRUE(says(judge_drape(run, q), "1 particle is inside the body"));
  run = good_run();
  run.at_rest = false;
  EXPECT_TRUE(says(judge_drape(run, q), "did not come to rest within 100 steps"));
  EXPECT_TRUE(judge_drape(good_run(), q).ok);
}

// From the patterns alone: a skirt's waist and hem; a T-shirt's neck, hem
// and two sleeve ends; a sleeveless dress's neck, hem and two armholes.
TEST(DrapeQuality, PatternOpeningsAreTheGarmentsOpenings) {
  const struct {
    const char* garment;
    int openings;
  } cases[] = {{"straight_skirt", 2}, {"aline_skirt", 2}, {"tshirt", 4}, {"sleeveless_dress", 4}};
  for (const auto& c : cases) {
    const Garment g = make_sample_garment(c.garment);
    ClothModel model = garment_cloth(g, 2.0, cylinder_placement);
    const DrapeQuality q =
        measure_drape_quality(g, model, 2.0, test::default_avatar(),
                              std::vector<BodyPart>(g.pieces.size(), BodyPart::kTorso));
    EXPECT_EQ(q.pattern_openings, c.openings) << c.garment;
    // Unsewn, every piece is a loop of its own.
    EXPECT_EQ(q.boundary_loops, static_cast<int>(g.pieces.size())) << c.garment;
  }
}

}  // namespace
}  // namespace toile
