// A pattern placed in 3D for a dataset's body, carried onto the body being
// dressed (issue 15 item 2): the map between two bodies' landmarks on its
// own, then the public datasets' garments carried onto bodies of other
// frames, checked against the dressed body's own landmarks and skeleton.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <string>

#include "drape/default_avatar.hpp"
#include "test_util.hpp"
#include "toile/collide/body_collider.hpp"
#include "toile/drape/body.hpp"
#include "toile/drape/body_map.hpp"
#include "toile/drape/body_parts.hpp"
#include "toile/drape/body_placement.hpp"
#include "toile/drape/reference_bodies.hpp"
#include "toile/error.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/piece_role.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

using V = Eigen::Vector3d;

Landmarks scaled(const Landmarks& l, double s, const V& shift) {
  Landmarks out = l;
  for (auto& [name, p] : out.points) p = s * p + shift;
  return out;
}

TEST(BodyMap, BetweenABodyAndItselfIsTheIdentity) {
  const Landmarks& l = test::default_avatar().landmarks;
  const BodyMap map(l, l);
  for (const char* name : {"hips_front", "waist_left", "bust_back", "crotch", "neck_front"}) {
    EXPECT_NEAR((map.torso(l.at(name)) - l.at(name)).norm(), 0.0, 1e-9) << name;
  }
  EXPECT_TRUE(map.turn(BodyPart::kLeftArm).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

// Onto the same body 10% larger and moved: every torso landmark lands on
// its scaled place, and a point between levels as well (the map is linear
// in height between levels and in width and depth across a section).
TEST(BodyMap, FollowsAScaledAndMovedBody) {
  const Landmarks& l = test::default_avatar().landmarks;
  const V shift(0.3, -0.9, 0.2);
  const BodyMap map(l, scaled(l, 1.1, shift));
  for (const char* name : {"hips_front", "hips_back", "waist_right", "underbust_left", "bust_front",
                           "crotch", "knee_left", "neck"}) {
    EXPECT_NEAR((map.torso(l.at(name)) - (1.1 * l.at(name) + shift)).norm(), 0.0, 1e-9) << name;
  }
  const V between = 0.5 * (l.at("hips_left") + l.at("waist_left"));
  EXPECT_NEAR((map.torso(between) - (1.1 * between + shift)).norm(), 0.0, 1e-9);
  // A limb turns with nothing to turn: the same directions.
  EXPECT_TRUE(map.turn(BodyPart::kRightLeg).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
}

TEST(ReferenceBodies, AreFoundByNameAndOthersRefused) {
  EXPECT_EQ(reference_body("garmentcode").name, "garmentcode");
  EXPECT_EQ(reference_body("garment_pattern_generator").name, "garment_pattern_generator");
  try {
    reference_body("mannequin");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mannequin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("garmentcode"), std::string::npos) << e.what();
  }
}

const std::filesystem::path kPatterns = test::shared_data() / "patterns";
const std::filesystem::path kBodies = test::shared_data() / "bodies";

// The pieces as placed, measured against the dressed body's own landmarks
// and skeleton: each piece's mean point lies by the body part its role
// names, between the heights that part spans, and no probe starts inside.
void expect_on_the_body(const Garment& g, const DrapeBody& body) {
  const BodyCollider collider(body.mesh);
  const BodyPlacement placed = place_on_body(g, body, collider);
  ASSERT_TRUE(placed.uses_pattern_placement);
  const BodySkeleton skeleton = body_skeleton(body.landmarks);
  const Landmarks& l = body.landmarks;
  for (const Piece& piece : g.pieces) {
    V mean = V::Zero();
    double top = -std::numeric_limits<double>::infinity();
    for (const Vec2& v : piece.outline) {
      const V p = placed.place(piece, v);
      mean += p;
      top = std::max(top, p.y());
      EXPECT_GT(collider.signed_distance(p, 0.05), 0.0) << piece.name << " starts inside";
    }
    mean /= static_cast<double>(piece.outline.size());
    const PieceRole role = piece_role(piece.name);
    if (role.sleeve && role.part) {
      EXPECT_LT(nearest_on_chain(skeleton.chain(*role.part), mean).distance,
                nearest_on_chain(skeleton.chain(BodyPart::kTorso), mean).distance)
          << piece.name << " is not by its arm";
    } else {
      // A torso or leg piece hangs from somewhere between the knees and the
      // neck, its middle within the hips' width of the body's centre line.
      EXPECT_GT(top, l.at("knee_left").y()) << piece.name;
      EXPECT_LT(top, l.at("neck").y() + 0.05) << piece.name;
      EXPECT_LT(std::abs(mean.x() - l.at("hips").x()),
                l.at("hips_left").x() - l.at("hips_right").x())
          << piece.name;
    }
  }
}

Garment shared_pattern(const std::string& file) {
  const Pattern p = load_garmentcode(kPatterns / file);
  return p.garments.front();
}

// GPG's skirt is placed round the SMPL template's pelvis, 1 m below where
// a body with its feet at 0 has its hips: kept as it is, it would start
// below the avatar's knees. Carried, it lands round the avatar's hips.
TEST(CarriedPlacement, PutsAPelvisFrameSkirtOnTheAvatarsHips) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const Garment skirt = shared_pattern("garment_pattern_generator/skirts/skirt_2_panels.json");
  ASSERT_EQ(skirt.placed_for, "garment_pattern_generator");
  const DrapeBody& avatar = test::default_avatar();
  expect_on_the_body(skirt, avatar);
  const BodyCollider collider(avatar.mesh);
  const BodyPlacement placed = place_on_body(skirt, avatar, collider);
  double top = -std::numeric_limits<double>::infinity();
  for (const Piece& piece : skirt.pieces)
    for (const Vec2& v : piece.outline) top = std::max(top, placed.place(piece, v).y());
  EXPECT_GT(top, avatar.landmarks.at("hips").y());
  EXPECT_LT(top, avatar.landmarks.at("underbust").y());
}

// GarmentCode's jumpsuit (12 pieces, sleeves included) made for its mean
// body, carried onto SMPL's average man in A-pose and onto GPG's template
// with its pelvis at the origin.
TEST(CarriedPlacement, PutsAJumpsuitOnOtherBodiesPartByPart) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const Garment js = shared_pattern("garmentcode/js_mean_all_specification.json");
  ASSERT_EQ(js.placed_for, "garmentcode");
  for (const char* body :
       {"garmentcode_m_smpl_average_A40.obj", "gpg_f_smpl_template_TA_pose.obj"}) {
    SCOPED_TRACE(body);
    expect_on_the_body(js, load_body(kBodies / body));
  }
}

// A placement in the dressed body's own frame (no body named) is kept as
// it is; a body name Toile does not know is refused.
TEST(CarriedPlacement, KeepsAPlacementMadeForThisBodyAndRefusesUnknownBodies) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  Garment skirt = shared_pattern("garmentcode/flare_skirt_specification.json");
  const DrapeBody& avatar = test::default_avatar();
  const BodyCollider collider(avatar.mesh);
  skirt.placed_for.clear();
  const BodyPlacement kept = place_on_body(skirt, avatar, collider);
  const Piece& piece = skirt.pieces.front();
  EXPECT_NEAR(
      (kept.place(piece, piece.outline[0]) - 0.01 * *own_position_cm(piece, piece.outline[0]))
          .norm(),
      0.0, 1e-12);
  skirt.placed_for = "mannequin";
  EXPECT_THROW(place_on_body(skirt, avatar, collider), InputError);
}

// Pieces as placed: their mean points and tops (m).
struct Placed {
  V mean = V::Zero();
  double top = -std::numeric_limits<double>::infinity();
};

Placed placed_piece(const BodyPlacement& placement, const Piece& piece) {
  Placed out;
  for (const Vec2& v : piece.outline) {
    const V p = placement.place(piece, v);
    out.mean += p;
    out.top = std::max(out.top, p.y());
  }
  out.mean /= static_cast<double>(piece.outline.size());
  return out;
}

// The T-shirt with its arrangement and constraint points taken away: its
// pieces are arranged from their names, each said in a note: the bodice's
// tops at the shoulders, front before and back behind the body, each
// sleeve by its arm.
TEST(ArrangementFromNames, PlacesATShirtThatHasNone) {
  Garment tee = make_sample_garment("tshirt");
  for (Piece& piece : tee.pieces) piece.arrangement.reset();
  tee.constraints.clear();
  const DrapeBody& avatar = test::default_avatar();
  const BodyCollider collider(avatar.mesh);
  const BodyPlacement placed = place_on_body(tee, avatar, collider);
  EXPECT_EQ(placed.notes.size(), tee.pieces.size());
  const Landmarks& l = avatar.landmarks;
  const BodySkeleton skeleton = body_skeleton(l);
  const double shoulders = 0.5 * (l.at("neck_shoulder_left").y() + l.at("neck_shoulder_right").y());
  for (const Piece& piece : tee.pieces) {
    const Placed p = placed_piece(placed, piece);
    const PieceRole role = piece_role(piece.name);
    if (role.sleeve) {
      ASSERT_TRUE(role.part) << piece.name;
      EXPECT_LT(nearest_on_chain(skeleton.chain(*role.part), p.mean).distance,
                nearest_on_chain(skeleton.chain(BodyPart::kTorso), p.mean).distance)
          << piece.name;
    } else {
      EXPECT_NEAR(p.top, shoulders, 1e-9) << piece.name;
      EXPECT_EQ(p.mean.z() > l.at("bust").z(), piece.side == PieceSide::kFront) << piece.name;
    }
  }
}

// GarmentCode's jumpsuit told to ignore its own placement (auto): twelve
// halves and sleeves, each on its own side of the body; the trouser legs'
// tops at the waist, the bodice's at the shoulders.
TEST(ArrangementFromNames, PutsEachHalfOfAJumpsuitOnItsSide) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  const Garment js = shared_pattern("garmentcode/js_mean_all_specification.json");
  const DrapeBody& avatar = test::default_avatar();
  const BodyCollider collider(avatar.mesh);
  PlacementSettings settings;
  settings.mode = PlacementMode::kAuto;
  const BodyPlacement placed = place_on_body(js, avatar, collider, settings);
  EXPECT_FALSE(placed.uses_pattern_placement);
  const Landmarks& l = avatar.landmarks;
  for (const Piece& piece : js.pieces) {
    const Placed p = placed_piece(placed, piece);
    const PieceRole role = piece_role(piece.name);
    ASSERT_TRUE(role.left_right) << piece.name;
    EXPECT_EQ(p.mean.x() > l.at("hips").x(), *role.left_right > 0) << piece.name;
    if (role.leg) {
      EXPECT_NEAR(p.top, l.at("waist").y(), 1e-9) << piece.name;
    }
  }
}

}  // namespace
}  // namespace toile
