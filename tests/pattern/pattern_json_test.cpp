#include "toile/pattern/pattern_json.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

// A garment that uses every field of the model, optional ones included,
// with values that are awkward to print (thirds, tiny and huge exponents).
Garment full_garment() {
  Garment g;
  g.name = "wrap \"top\" — ü";
  g.fabric = "cotton/jersey~1";
  g.placed_for = "garmentcode";
  g.size = "38/M";
  Piece front;
  front.name = "front";
  front.outline = {{0, 0}, {40.1, 0}, {40.1, 1.0 / 3.0}, {40.1, 60}, {0, 60}};
  front.side = PieceSide::kFront;
  front.grain_deg = 2.5e-7;
  front.edges = {{"hem", {0, 1}}, {"side", {1, 3}}, {"neck_to_hem", {3, 0}}};
  front.arrangement = Arrangement{"chest", PieceSide::kFront, Vec3(0.1, -1e-300, 12.75), 17.0 / 7};
  front.translation_cm = Vec3(1e-5, 98.7654321, -0.0);
  front.rotation_deg = Vec3(180, -90.00000000000001, std::numbers::pi);
  Piece back;
  back.name = "back";
  back.outline = {{0, 0}, {40.1, 0}, {40.1, 60}, {0, 60}};
  back.side = PieceSide::kBack;
  back.grain_deg = -45;
  back.edges = {{"side", {1, 2}}};
  back.notches = {{{40.1, 30}, 180, NotchKind::kSlit, 0, 0},
                  {{1.0 / 3, 0}, -90, NotchKind::kCastle, 0.6, 1e-3}};
  back.internal_lines = {{{10, 10}, {10, 50}}, {{5, 5}, {6, 6}, {7, 5}}};
  back.drill_holes = {{20, 40}};
  back.cut_outline = {{-1, -1}, {41.1, -1}, {41.1, 61}, {-1, 61}};
  back.quantity = 2;
  back.quantity_mirrored = 1;
  back.material = "lining — Bemberg";
  back.arrangement = Arrangement{"back", PieceSide::kBack, Vec3::Zero(), 0.0};
  g.pieces = {front, back};
  g.seams = {{"side", {"front", {1, 3}}, {"back", {1, 2}}, false},
             {"", {"front", {3, 0}}, {"back", {3, 0}}, true}};
  g.constraints = {{"front", {20.05, 59.5}, "neck"}, {"back", {1.0 / 7, 0.1}, "waist"}};
  return g;
}

Garment minimal_garment() {
  Garment g;
  g.name = "square";
  Piece p;
  p.name = "p";
  p.outline = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.pieces = {p};
  return g;
}

std::string pattern_json_error(std::string_view text) {
  return test::error_message([&] { parse_pattern_json(text, "t.json"); });
}

// A minimal valid file with `piece` as its only piece's JSON.
std::string with_piece(const std::string& piece) {
  return R"({"format": "toile-pattern", "version": 1, "garments": [{"name": "g", "pieces": [)" +
         piece + "]}]}";
}

TEST(PatternJson, RoundTripsEveryFieldExactly) {
  Pattern p;
  p.garments = {full_garment(), minimal_garment()};
  for (const std::string& name : sample_garment_names()) {
    p.garments.push_back(make_sample_garment(name));
  }
  const std::string text = pattern_to_json(p);
  const Pattern back = parse_pattern_json(text, "mem");
  EXPECT_EQ(back, p);
  // The writer is deterministic: writing what was read gives the same text.
  EXPECT_EQ(pattern_to_json(back), text);
  // -0.0 == 0.0, so check the sign of zero (and a subnormal) bit for bit.
  const Piece& front = back.garments[0].pieces[0];
  EXPECT_TRUE(std::signbit(front.translation_cm->z()));
  EXPECT_EQ(front.arrangement->offset_cm.y(), -1e-300);
}

TEST(PatternJson, SavesAndLoadsAFile) {
  test::TempDir dir;
  Pattern p;
  p.garments = {full_garment()};
  const auto path = dir.path() / "wrap.toile.json";
  save_pattern_json(p, path);
  EXPECT_EQ(load_pattern_json(path), p);
  EXPECT_THROW(load_pattern_json(dir.path() / "missing.json"), InputError);
}

TEST(PatternJson, DoublesComeBackBitForBit) {
  // Random doubles with full mantissas and exponents from 1e-300 to 1e5 in a
  // star-shaped (so counter-clockwise) outline, and random rotations.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 4);
  Garment g = minimal_garment();
  Piece& p = g.pieces[0];
  p.outline.clear();
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5 * unit(rng)) / n;
    const double r = 1 + 9 * unit(rng);
    p.outline.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  for (int k = 0; k < 200; ++k) {
    g.constraints.push_back({"p",
                             {(unit(rng) - 0.5) * std::pow(10.0, exponent(rng)),
                              unit(rng) * std::pow(10.0, exponent(rng))},
                             "hip"});
  }
  p.rotation_deg = Vec3(unit(rng) * 360, -unit(rng), unit(rng) * 1e-200);
  Pattern pattern;
  pattern.garments = {g};
  const Pattern back = parse_pattern_json(pattern_to_json(pattern), "mem");
  ASSERT_EQ(back, pattern);
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  const Garment& h = back.garments[0];
  for (std::size_t k = 0; k < p.outline.size(); ++k) {
    ASSERT_EQ(bits(h.pieces[0].outline[k].x()), bits(p.outline[k].x()));
    ASSERT_EQ(bits(h.pieces[0].outline[k].y()), bits(p.outline[k].y()));
  }
  for (std::size_t k = 0; k < g.constraints.size(); ++k) {
    ASSERT_EQ(bits(h.constraints[k].point_cm.x()), bits(g.constraints[k].point_cm.x()));
  }
}

TEST(PatternJson, OptionalFieldsTakeTheirDefaults) {
  const Pattern p =
      parse_pattern_json(with_piece(R"({"name": "p", "outline": [[0, 0], [2, 0], [0, 2]],
                     "arrangement": {"landmark": "hip"}})"),
                         "t.json");
  ASSERT_EQ(p.garments.size(), 1u);
  const Garment& g = p.garments[0];
  EXPECT_EQ(g.fabric, "");
  EXPECT_TRUE(g.seams.empty());
  EXPECT_TRUE(g.constraints.empty());
  const Piece& piece = g.pieces[0];
  EXPECT_EQ(piece.side, PieceSide::kFront);
  EXPECT_EQ(piece.grain_deg, 0.0);
  EXPECT_TRUE(piece.edges.empty());
  EXPECT_FALSE(piece.translation_cm);
  EXPECT_FALSE(piece.rotation_deg);
  ASSERT_TRUE(piece.arrangement);
  EXPECT_EQ(*piece.arrangement, (Arrangement{"hip", PieceSide::kFront, Vec3::Zero(), 0.0}));
  // Integers are fine where numbers are expected.
  EXPECT_EQ(piece.outline[1], Vec2(2, 0));
}

TEST(PatternJson, ErrorsNameTheJsonPointerAndWhatWasExpected) {
  // A missing outline.
  std::string e = pattern_json_error(with_piece(R"({"name": "p"})"));
  EXPECT_NE(e.find("t.json: at /garments/0/pieces/0/outline: missing; expected the outline"),
            std::string::npos)
      << e;
  // A wrong type.
  e = pattern_json_error(
      with_piece(R"({"name": "p", "grain_deg": "12", "outline": [[0,0],[1,0],[0,1]]})"));
  EXPECT_NE(e.find("/garments/0/pieces/0/grain_deg: expected a number, got the string \"12\""),
            std::string::npos)
      << e;
  // A point with three coordinates.
  e = pattern_json_error(with_piece(R"({"name": "p", "outline": [[0,0],[1,0,5],[0,1]]})"));
  EXPECT_NE(e.find("/garments/0/pieces/0/outline/1: expected a point [x, y]"), std::string::npos)
      << e;
  // An unknown key, named.
  e = pattern_json_error(
      with_piece(R"({"name": "p", "colour": "red", "outline": [[0,0],[1,0],[0,1]]})"));
  EXPECT_NE(e.find("/garments/0/pieces/0/colour: unknown key 'colour'"), std::string::npos) << e;
  // An edge beyond the outline.
  e = pattern_json_error(with_piece(
      R"({"name": "p", "outline": [[0,0],[1,0],[0,1]],
          "edges": [{"name": "x", "from": 0, "to": 3}]})"));
  EXPECT_NE(e.find("/garments/0/pieces/0/edges/0/to: vertex 3 is beyond the outline's 3 points"),
            std::string::npos)
      << e;
  // A negative index and a fractional one.
  e = pattern_json_error(with_piece(
      R"({"name": "p", "outline": [[0,0],[1,0],[0,1]],
          "edges": [{"name": "x", "from": -1, "to": 1.5}]})"));
  EXPECT_NE(e.find("/edges/0/from: expected a vertex index"), std::string::npos) << e;
  // Out of range.
  e = pattern_json_error(
      with_piece(R"({"name": "p", "grain_deg": 1e9, "outline": [[0,0],[1,0],[0,1]]})"));
  EXPECT_NE(e.find("/grain_deg: expected a number from -3600.0 to 3600.0, got 1000000000.0"),
            std::string::npos)
      << e;
}

TEST(PatternJson, AnUnknownSeamPieceIsReportedByValidation) {
  const std::string e = pattern_json_error(
      R"({"format": "toile-pattern", "version": 1, "garments": [{"name": "tee",
          "pieces": [{"name": "front", "outline": [[0,0],[10,0],[10,10],[0,10]]}],
          "seams": [{"name": "side", "a": {"piece": "front", "from": 1, "to": 2},
                     "b": {"piece": "sleeve", "from": 0, "to": 1}}]}]})");
  EXPECT_EQ(e, "t.json: garment 'tee', seam 1 'side': no piece named 'sleeve'");
}

TEST(PatternJson, AClockwiseOutlineIsRefused) {
  const std::string e =
      pattern_json_error(with_piece(R"({"name": "p", "outline": [[0,0],[0,1],[1,0]]})"));
  EXPECT_NE(
      e.find("t.json: garment 'g', piece 'p': outline must enclose an area, counter-clockwise"),
      std::string::npos)
      << e;
}

TEST(PatternJson, MalformedJsonGivesTheBytePosition) {
  // The stray second comma is byte 43, counting from 1 as nlohmann does.
  const std::string text = R"({"format": "toile-pattern", "version": 1, ,})";
  std::string e = pattern_json_error(text);
  EXPECT_NE(e.find("t.json: byte 43: malformed JSON: parse error at line 1, column 43"),
            std::string::npos)
      << e;
  EXPECT_NE(pattern_json_error("").find("t.json: byte 1: malformed JSON"), std::string::npos);
  // A number beyond a double's range: nlohmann gives no byte, so the
  // reader finds the literal, which starts at byte 40 (Python: text.find + 1).
  e = pattern_json_error(R"({"format": "toile-pattern", "version": 1e999, "garments": []})");
  EXPECT_NE(e.find("t.json: byte 40: malformed JSON: number overflow parsing '1e999'"),
            std::string::npos)
      << e;
}

TEST(PatternJson, TheHeaderIsChecked) {
  EXPECT_NE(pattern_json_error("[]").find("at the top level: expected a toile-pattern object"),
            std::string::npos);
  EXPECT_NE(pattern_json_error(R"({"format": "toile-cloth", "version": 1, "garments": []})")
                .find("at /format: expected \"toile-pattern\", got the string \"toile-cloth\""),
            std::string::npos);
  EXPECT_NE(pattern_json_error(R"({"format": "toile-pattern", "version": 3, "garments": []})")
                .find("at /version: unsupported toile-pattern version 3"),
            std::string::npos);
  EXPECT_NE(pattern_json_error(
                R"({"format": "toile-pattern", "version": 1, "units": "mm", "garments": []})")
                .find("at /units: expected \"cm\""),
            std::string::npos);
  EXPECT_NE(
      pattern_json_error(R"({"pattern": {"panels": {}}})").find("looks like a GarmentCode pattern"),
      std::string::npos);
  // No garments at all is a valid (empty) pattern.
  EXPECT_TRUE(
      parse_pattern_json(R"({"format": "toile-pattern", "version": 1, "garments": []})", "t")
          .garments.empty());
}

TEST(PatternJson, TheWriterRefusesWhatJsonCannotHold) {
  Pattern p;
  p.garments = {minimal_garment()};
  p.garments[0].pieces[0].grain_deg = std::numeric_limits<double>::quiet_NaN();
  try {
    pattern_to_json(p);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/garments/0/pieces/0/grain_deg"), std::string::npos)
        << e.what();
  }
  p.garments = {minimal_garment()};
  p.garments[0].name = "bad \xff name";
  EXPECT_THROW(pattern_to_json(p), OutputError);
}

TEST(PatternJson, TheTextIsTheDocumentedLayout) {
  Pattern p;
  p.garments = {minimal_garment()};
  const nlohmann::json j = nlohmann::json::parse(pattern_to_json(p));
  EXPECT_EQ(j["format"], "toile-pattern");
  EXPECT_EQ(j["version"], 1);  // nothing of version 2's
  EXPECT_EQ(j["units"], "cm");
  Pattern marked = p;
  marked.garments[0].pieces[0].notches = {{{1, 0.5}, 0, NotchKind::kU, 0, 0}};
  const nlohmann::json m = nlohmann::json::parse(pattern_to_json(marked));
  EXPECT_EQ(m["version"], 2);
  EXPECT_EQ(m["garments"][0]["pieces"][0]["notches"][0]["kind"], "u");
  EXPECT_EQ(j["garments"][0]["pieces"][0]["outline"][2], nlohmann::json::array({1.0, 1.0}));
  // Points are written one per line.
  EXPECT_NE(
      pattern_to_json(p).find("\"outline\": [\n            [0.0, 0.0],\n            [1.0, 0.0],\n"),
      std::string::npos)
      << pattern_to_json(p);
}

}  // namespace
}  // namespace toile
