#include "toile/pattern/cloth_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

std::string error_of(std::string_view text) {
  return test::error_message([&] { parse_cloth(text, "g.cloth"); });
}

// The paper's Table 1 fields only, positionally, with no keywords or header:
// 1 garment, a 10 × 10 workspace, 2 pieces of 3 × 2 grid points, sewn along
// one column.
constexpr const char* kTable1Only = R"(1
10 10
2
left 3 2
2
0 0 2
1 0 2
1
1 2 0.25 0 0
right 3 2
2
0 0 2
1 0 2
0
2 left right
0 2 0 0
1 2 1 0
)";

TEST(ClothFormat, AFileWithOnlyTheTable1FieldsReads) {
  const ClothFile f = parse_cloth(kTable1Only, "t.cloth");
  EXPECT_EQ(f.grid_cm, 1.0);
  EXPECT_EQ(f.workspace_width, 10);
  ASSERT_EQ(f.garments.size(), 1u);
  const ClothGarment& g = f.garments[0];
  ASSERT_EQ(g.pieces.size(), 2u);
  EXPECT_EQ(g.pieces[0].name, "left");
  EXPECT_EQ(g.pieces[0].spans.size(), 2u);
  EXPECT_EQ(g.pieces[0].corrections[0], (ClothCorrection{1, 2, 0.25, 0, 0}));
  ASSERT_EQ(g.sewings.size(), 1u);
  EXPECT_EQ(g.sewings[0].pairs.size(), 2u);
  const GridNodes nodes = cloth_piece_nodes(g.pieces[0], f.grid_cm);
  EXPECT_EQ(nodes.size(), 6u);
  EXPECT_EQ(nodes.at({2, 1}).position, Vec2(2.25, 1.0));  // grid (x 2, y 1) moved by dx
}

TEST(ClothFormat, SampleGarmentsRoundTripExactlyAndSeveralGarmentsShareAFile) {
  ClothFile f;
  f.grid_cm = 2.0;
  f.workspace_width = 200;
  f.workspace_height = 150;
  for (const std::string& name : sample_garment_names()) {
    f.garments.push_back(garment_to_cloth(make_sample_garment(name), f.grid_cm));
  }
  const std::string text = cloth_to_text(f);
  const ClothFile back = parse_cloth(text, "s.cloth");
  EXPECT_EQ(back, f);
  EXPECT_EQ(cloth_to_text(back), text);
  const test::TempDir dir;
  save_cloth(f, dir.path() / "s.cloth");
  EXPECT_EQ(load_cloth(dir.path() / "s.cloth"), f);
}

TEST(ClothFormat, ConversionKeepsParticlesSeamsAndLengths) {
  const Garment dress = make_sample_garment("sleeveless_dress");
  const double h = 2.0;
  const ClothGarment cloth = garment_to_cloth(dress, h);
  for (std::size_t k = 0; k < dress.pieces.size(); ++k) {
    const PieceMesh direct = discretize_piece(dress.pieces[k], h);
    const PieceMesh via = build_piece_mesh(cloth_piece_nodes(cloth.pieces[k], h), h);
    EXPECT_EQ(via.positions.size(), direct.positions.size());
    // A .cloth has its nodes, not its outline: the slivers of three outline
    // nodes across a concave corner (the waist's notch), which the outline
    // leaves out, stay (a few cm² of 2,400 or more).
    EXPECT_NEAR(mesh_area(via), mesh_area(direct), 1e-3 * mesh_area(direct));
    EXPECT_GE(mesh_area(via), mesh_area(direct) - 1e-6);
  }
  ASSERT_EQ(cloth.sewings.size(), dress.seams.size());
  EXPECT_EQ(cloth.constraints.size(), dress.constraints.size());
  // Back to a pattern: outlines from the mesh boundary, seams from the sewing.
  const Garment back = cloth_to_garment(cloth, h);
  EXPECT_NO_THROW(validate_garment(back, std::numeric_limits<double>::infinity()));
  ASSERT_EQ(back.seams.size(), dress.seams.size());
  for (std::size_t k = 0; k < dress.seams.size(); ++k) {
    EXPECT_NEAR(check_seam(back, back.seams[k]).length_a_cm,
                check_seam(dress, dress.seams[k]).length_a_cm, 2 * h)
        << k;
    EXPECT_NEAR(check_seam(back, back.seams[k]).length_b_cm,
                check_seam(dress, dress.seams[k]).length_b_cm, 2 * h)
        << k;
  }
}

// The same particles, sewing and constraints; the places to 1e-9 cm (a
// .cloth holds a node as an offset from its grid point, which can move its
// last bits).
void expect_same_cloth(const ClothGarment& a, const ClothGarment& b) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t k = 0; k < a.pieces.size(); ++k) {
    const ClothPiece& p = a.pieces[k];
    const ClothPiece& q = b.pieces[k];
    EXPECT_EQ(p.spans, q.spans) << p.name;
    ASSERT_EQ(p.corrections.size(), q.corrections.size()) << p.name;
    for (std::size_t c = 0; c < p.corrections.size(); ++c) {
      EXPECT_EQ(p.corrections[c].x, q.corrections[c].x);
      EXPECT_EQ(p.corrections[c].y, q.corrections[c].y);
      EXPECT_NEAR(p.corrections[c].dx, q.corrections[c].dx, 1e-9);
      EXPECT_NEAR(p.corrections[c].dy, q.corrections[c].dy, 1e-9);
    }
  }
  EXPECT_EQ(a.sewings, b.sewings);
  EXPECT_EQ(a.constraints, b.constraints);
  EXPECT_EQ(a.arrangements, b.arrangements);
}

void expect_same_garment(const Garment& a, const Garment& b) {
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t k = 0; k < a.pieces.size(); ++k) {
    ASSERT_EQ(a.pieces[k].outline.size(), b.pieces[k].outline.size()) << a.pieces[k].name;
    for (std::size_t v = 0; v < a.pieces[k].outline.size(); ++v) {
      EXPECT_LE((a.pieces[k].outline[v] - b.pieces[k].outline[v]).norm(), 1e-9);
    }
  }
  EXPECT_EQ(a.seams, b.seams);
  ASSERT_EQ(a.constraints.size(), b.constraints.size());
  for (std::size_t k = 0; k < a.constraints.size(); ++k) {
    EXPECT_LE((a.constraints[k].point_cm - b.constraints[k].point_cm).norm(), 1e-9);
  }
}

// The garment with every piece turned and moved off the grid, so its
// outlines cross the grid lines anywhere.
Garment turned(Garment g, double degrees, const Vec2& shift) {
  const double a = degrees * M_PI / 180.0;
  for (Piece& p : g.pieces) {
    for (Vec2& v : p.outline) {
      v = Vec2(std::cos(a) * v.x() - std::sin(a) * v.y(),
               std::sin(a) * v.x() + std::cos(a) * v.y()) +
          shift;
    }
  }
  for (ConstraintPoint& c : g.constraints) {
    c.point_cm = Vec2(std::cos(a) * c.point_cm.x() - std::sin(a) * c.point_cm.y(),
                      std::sin(a) * c.point_cm.x() + std::cos(a) * c.point_cm.y()) +
                 shift;
  }
  return g;
}

TEST(ClothFormat, ConvertingTwiceGivesWhatConvertingOnceGives) {
  for (const std::string& name : sample_garment_names()) {
    // The default grid and a coarser one; 1 cm (four times the particles)
    // for one garment.
    for (const double h : {name == "tshirt" ? 1.0 : 2.0, 3.0}) {
      for (const Garment& g :
           {make_sample_garment(name), turned(make_sample_garment(name), 17.0, Vec2(0.31, 0.77)),
            turned(make_sample_garment(name), -40.0, Vec2(-5.5, 2.25))}) {
        SCOPED_TRACE(name + " at " + std::to_string(h) + " cm");
        // Pattern → .cloth → pattern → .cloth → pattern.
        const ClothGarment once = garment_to_cloth(g, h);
        const Garment read_once = cloth_to_garment(once, h);
        const ClothGarment twice = garment_to_cloth(read_once, h);
        expect_same_cloth(twice, once);
        expect_same_garment(cloth_to_garment(twice, h), read_once);
      }
    }
  }
}

TEST(ClothFormat, ErrorsNameTheLineAndWhatWasExpected) {
  EXPECT_NE(error_of("toile-cloth 9\n1\n").find("g.cloth:1: unsupported .cloth version 9"),
            std::string::npos);
  EXPECT_NE(error_of("1\n10 10\n").find("g.cloth:3: expected the piece count"), std::string::npos)
      << error_of("1\n10 10\n");
  EXPECT_NE(error_of("1\n10 10\n1\np 3 2\n1\n0 0 x\n").find("g.cloth:6: expected x2"),
            std::string::npos)
      << error_of("1\n10 10\n1\np 3 2\n1\n0 0 x\n");
  EXPECT_NE(error_of("1\n10 10\n1\np 3 2\n1\n0 0 5\n")
                .find("g.cloth:6: expected x2 (an integer in [0, 2])"),
            std::string::npos);
  EXPECT_NE(error_of("1\n10 10\n1\np 3 2\n1\n0 0 2\n1\n1 1 0 0 0\n")
                .find("correction of (1, 1), which no point record covers"),
            std::string::npos);
  EXPECT_NE(
      error_of("1\n10 10\n1\np 3 2\n1\n0 0 2\n0\n1 p q\n0 0 0 0\n").find("no piece of that name"),
      std::string::npos);
  EXPECT_NE(error_of("1\n10 10\n1\np 3 2\n1\n0 0 2\n0\n7\n")
                .find("g.cloth:8: expected the end of the file"),
            std::string::npos)
      << error_of("1\n10 10\n1\np 3 2\n1\n0 0 2\n0\n7\n");
  EXPECT_NE(error_of("1\n10 10\n1\np 3 2\n1\n0 0 2\n1\n0 1 nan 0 0\n").find("a finite number"),
            std::string::npos);
}

TEST(ClothFormat, SewingRecordsInEitherOrderGiveTheSameSeam) {
  // kTable1Only sews left's column x = 2 (from (2, 0) to (2.25, 1): its
  // node (2, 1) is corrected by 0.25 cm) to right's column x = 0 (1 cm).
  // Listing the records bottom-up instead of top-down must not turn the
  // seam into the rest of the outline.
  std::string reversed = kTable1Only;
  const std::string down = "0 2 0 0\n1 2 1 0\n", up = "1 2 1 0\n0 2 0 0\n";
  reversed.replace(reversed.find(down), down.size(), up);
  for (const std::string& text : {std::string(kTable1Only), reversed}) {
    const ClothFile f = parse_cloth(text, "t.cloth");
    const Garment g = cloth_to_garment(f.garments[0], f.grid_cm);
    ASSERT_EQ(g.seams.size(), 1u);
    const SeamCheck c = check_seam(g, g.seams[0]);
    EXPECT_NEAR(c.length_a_cm, std::hypot(1.0, 0.25), 1e-9);
    EXPECT_NEAR(c.length_b_cm, 1.0, 1e-9);
  }
}

TEST(ClothFormat, OversizedSmallAndUnwritablePiecesAreRefused) {
  EXPECT_NE(error_of("1\n10 10\n1\np 100000 100000\n0\n0\n").find("more than the 4000000"),
            std::string::npos);
  Garment tiny;
  tiny.name = "g";
  Piece p;
  p.name = "speck";
  p.outline = {{0.1, 0.1}, {0.4, 0.1}, {0.4, 0.4}};
  tiny.pieces = {p};
  EXPECT_THROW(garment_to_cloth(tiny, 2.0), InputError);
  Piece huge = p;
  huge.outline = {{0, 0}, {5000, 0}, {5000, 5000}, {0, 5000}};
  EXPECT_THROW(discretize_nodes(huge, 1.0), InputError);
  ClothFile f = parse_cloth(kTable1Only, "t.cloth");
  f.garments[0].pieces[0].name = "front panel";
  EXPECT_THROW(cloth_to_text(f), OutputError);
  f.garments[0].pieces[0].name = "7";
  EXPECT_THROW(cloth_to_text(f), OutputError);
}

// A .cloth piece has no outline, so a dart would come back filled in:
// converting a garment with one is refused, naming the dart.
TEST(ClothFormat, AGarmentWithADartIsRefused) {
  Garment g;
  g.name = "darted";
  Piece p;
  p.name = "p";
  p.outline = {{0, 0}, {40, 0}, {40, 30}, {22, 30}, {20, 18}, {18, 30}, {0, 30}};
  g.pieces = {p};
  g.seams = {{"waist_dart", {"p", {3, 4}}, {"p", {4, 5}}, false}};
  try {
    garment_to_cloth(g, 2.0);
    FAIL() << "converted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waist_dart"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("JSON"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace toile
