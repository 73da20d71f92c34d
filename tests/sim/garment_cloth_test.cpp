#include "toile/sim/garment_cloth.hpp"

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/fabric_properties.hpp"
#include "toile/sim/sewing.hpp"

namespace toile {
namespace {

TEST(GarmentCloth, TheSampleSkirtSewsIntoOneTube) {
  // The straight skirt's two pieces start on a cylinder, front and back,
  // with their sides 0–5 cm apart; sewing closes both side seams below 1 mm
  // and merging gives one tube: a connected manifold with two boundary loops
  // (waist and hem), so V − E + F = 0.
  const Garment skirt = make_sample_garment("straight_skirt");
  ClothModel model = garment_cloth(skirt, 2.0, cylinder_placement);
  ASSERT_GT(model.seams.size(), 40u);
  SolverSettings settings;
  settings.gravity = Eigen::Vector3d::Zero();
  const SewingReport report = sew(model, fabric_preset("cotton_shirting"), settings, {});
  EXPECT_TRUE(report.sewn) << report.max_gap.back();
  EXPECT_LT(report.max_gap.back(), 1e-3);
  const MergedCloth merged = merge_sewn_pieces(model);
  std::map<std::pair<int, int>, int> edges;
  for (const Triangle& t : merged.model.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t.v[e], b = t.v[(e + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  int boundary_edges = 0;
  for (const auto& [e, n] : edges) {
    EXPECT_LE(n, 2);
    boundary_edges += n == 1;
  }
  const int v = merged.model.particle_count();
  EXPECT_EQ(v - static_cast<int>(edges.size()) + static_cast<int>(merged.model.triangles.size()),
            0);
  EXPECT_GT(boundary_edges, 0);
}

// The name of the edge a seam side runs along.
std::string edge_name(const Garment& g, const SeamSide& side) {
  for (const NamedEdge& e : g.find_piece(side.piece)->edges)
    if (e.span == side.span) return e.name;
  return "";
}

TEST(GarmentCloth, SeamPairsJoinTheSidesThatTheSeamNames) {
  const Garment dress = make_sample_garment("sleeveless_dress");
  const ClothModel model = garment_cloth(dress, 2.0, cylinder_placement);
  // Every seam pair joins the front (piece 0) to the back (piece 1). The
  // side seams pair particles at the same fraction of their lengths, below
  // the waist's notch (sides of one length) and above it (the front's 4 cm
  // of bust length spread along the seam); the shoulder seams (both pieces'
  // shoulders run from the shoulder point to the neck, 4 cm higher on the
  // front) pair a front point with the back point mirrored about the centre
  // lines, x − c_front ↦ c_back − x.
  const double back_centre = 30;                // (hip + 4) / 4 + 5 cm
  const double front_centre = back_centre + 1;  // the front is 2 cm wider
  const auto span_of = [&](const std::string& piece, const std::string& edge) {
    const Piece& p = *dress.find_piece(piece);
    for (const NamedEdge& e : p.edges)
      if (e.name == edge) {
        return std::pair{p.outline[static_cast<std::size_t>(e.span.from)].y(),
                         p.outline[static_cast<std::size_t>(e.span.to)].y()};
      }
    ADD_FAILURE() << piece << " has no edge " << edge;
    return std::pair{0.0, 1.0};
  };
  int side = 0, shoulder = 0;
  for (const SeamPair& p : model.seams) {
    EXPECT_NE(model.piece[p.a], model.piece[p.b]);
    const bool a_front = model.piece[p.a] == 0;
    const Vec2 a = model.uv_cm[a_front ? p.a : p.b], b = model.uv_cm[a_front ? p.b : p.a];
    const Seam& seam = dress.seams[static_cast<std::size_t>(p.seam)];
    if (seam.name.find("shoulder") == std::string::npos) {
      // The front's right side and the back's left side (or their mirrors)
      // run up from the hem; share of the way up each.
      const auto [f0, f1] = span_of(
          "front", seam.a.piece == "front" ? edge_name(dress, seam.a) : edge_name(dress, seam.b));
      const auto [b1, b0] = span_of(
          "back", seam.a.piece == "back" ? edge_name(dress, seam.a) : edge_name(dress, seam.b));
      const double fa = (a.y() - std::min(f0, f1)) / std::abs(f1 - f0);
      const double fb = (b.y() - std::min(b0, b1)) / std::abs(b1 - b0);
      EXPECT_NEAR(fa, fb, 0.03) << seam.name << ": " << a.transpose() << " / " << b.transpose();
      ++side;
    } else {
      EXPECT_NEAR(a.x() - front_centre, back_centre - b.x(), 1.5)
          << a.transpose() << " / " << b.transpose();
      EXPECT_NEAR(a.y() - 4, b.y(), 1.0);
      ++shoulder;
    }
  }
  EXPECT_GT(side, 40);
  // The shoulders' ends pair; where the two sides' particles fall at other
  // shares, they slide along the other side instead.
  int shoulder_sliders = 0;
  for (const SeamSlider& s : model.sliders) {
    if (dress.seams[static_cast<std::size_t>(s.seam)].name.find("shoulder") != std::string::npos) {
      ++shoulder_sliders;
    }
  }
  EXPECT_GE(shoulder, 4);
  EXPECT_GE(shoulder + shoulder_sliders, 8);
}

// A 40 × 30 cm piece with a 2.5 cm waist dart, 12 cm deep (apex (20, 18)),
// narrower than 1.5 grid spacings: the mesh bridges it, and each spring across the
// wedge is as long as it is with the dart closed (its end left of the dart
// turned about the apex onto the right leg), computed here by hand; each
// particle of the left leg is sewn to the right leg, paired or sliding.
TEST(GarmentCloth, ANarrowDartIsClosedByTheRestLengthsAcrossIt) {
  Garment g;
  g.name = "darted";
  Piece p;
  p.name = "p";
  p.outline = {{0, 0}, {40, 0}, {40, 30}, {21.25, 30}, {20, 18}, {18.75, 30}, {0, 30}};
  g.pieces = {p};
  g.seams = {{"dart", {"p", {3, 4}}, {"p", {4, 5}}, false}};
  const ClothModel m = garment_cloth(
      g, 2.0, [](const Piece&, const Vec2& q) { return Eigen::Vector3d(q.x(), q.y(), 0); });
  const Vec2 apex(20, 18);
  const double angle = -2 * std::atan(1.25 / 12.0);  // leg b (toward x < 20) onto leg a
  const Eigen::Rotation2D<double> close(angle);
  const auto in_wedge = [&](const Vec2& q) { return q.y() > 18 && q.y() < 30; };  // on x = 20
  int crossing = 0;
  for (const Spring& s : m.springs) {
    const Vec2 a = m.uv_cm[static_cast<std::size_t>(s.a)],
               b = m.uv_cm[static_cast<std::size_t>(s.b)];
    const double flat = 0.01 * (a - b).norm();
    const bool crosses_middle = (a.x() - 20) * (b.x() - 20) < 0;
    const Vec2 on_middle = a + (b - a) * ((20 - a.x()) / (b.x() - a.x()));
    if (crosses_middle && in_wedge(on_middle)) {
      ++crossing;
      const Vec2 left = a.x() < 20 ? a : b, right = a.x() < 20 ? b : a;
      EXPECT_NEAR(s.rest_length, 0.01 * (apex + close * (left - apex) - right).norm(), 1e-9);
      EXPECT_LT(s.rest_length, flat);
    } else if (!crosses_middle || on_middle.y() < 18) {
      EXPECT_NEAR(s.rest_length, flat, 1e-12);  // beside the dart or past its apex: as cut
    }
  }
  EXPECT_GT(crossing, 3);
  // Every particle on the left leg (other than the apex) is sewn.
  std::set<int> sewn;
  for (const SeamPair& pair : m.seams) sewn.insert({pair.a, pair.b});
  for (const SeamSlider& slider : m.sliders) sewn.insert(slider.particle);
  int on_left_leg = 0;
  for (int i = 0; i < m.particle_count(); ++i) {
    const Vec2 q = m.uv_cm[static_cast<std::size_t>(i)];
    const double x_on_leg = 20 - 1.25 * (q.y() - 18) / 12.0;
    if (q.y() > 18.1 && std::abs(q.x() - x_on_leg) < 0.05) {
      ++on_left_leg;
      EXPECT_TRUE(sewn.contains(i)) << q.transpose();
    }
  }
  EXPECT_GE(on_left_leg, 2);
}

}  // namespace
}  // namespace toile
