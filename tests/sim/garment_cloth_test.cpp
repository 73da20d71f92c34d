#include "toile/sim/garment_cloth.hpp"

#include <map>
#include <set>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace toile
