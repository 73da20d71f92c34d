#include "toile/pattern/freesewing.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "test_util.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

// A half front 20 × 50 cm cut on the fold along x = 0 (SVG frame, mm, y
// down), with a notch, and a sleeve cut twice.
constexpr const char* kParts = R"({
  "design": "tee", "units": "mm", "measurements_model": "model38",
  "measurements_mm": {"chest": 900, "waist": 700},
  "parts": {
    "tee.front": {"paths": {
      "seam": [{"type": "move", "to": [0, 500]}, {"type": "line", "to": [200, 500]},
               {"type": "curve", "cp1": [200, 300], "cp2": [200, 200], "to": [200, 0]},
               {"type": "line", "to": [0, 0]}, {"type": "close"}],
      "sa": [{"type": "move", "to": [0, 510]}, {"type": "line", "to": [210, 510]},
             {"type": "line", "to": [210, -10]}, {"type": "line", "to": [0, -10]},
             {"type": "close"}]}},
    "tee.sleeve": {"paths": {
      "seam": [{"type": "move", "to": [0, 0]}, {"type": "line", "to": [300, 0]},
               {"type": "line", "to": [250, 200]}, {"type": "line", "to": [50, 200]},
               {"type": "close"}]}}
  }
})";

constexpr const char* kSvg = R"svg(<svg xmlns="http://www.w3.org/2000/svg"
    xmlns:xlink="http://www.w3.org/1999/xlink">
  <g id="fs-stack-tee.front"><g id="fs-stack-tee.front-part-tee.front">
    <path class="note" marker-start="url(#cutonfoldFrom)" marker-end="url(#cutonfoldTo)"
          d="M 0,20 L 15,20 L 15,480 L 0,480" />
    <use x="200" y="150" xlink:href="#notch" />
    <text><tspan>plugin-annotations:cut,1,plugin-annotations:onFold</tspan></text>
  </g></g>
  <g id="fs-stack-tee.sleeve"><g id="fs-stack-tee.sleeve-part-tee.sleeve">
    <path marker-start="url(#grainlineFrom)" marker-end="url(#grainlineTo)" d="M 150,190 L 150,10" />
    <text><tspan>plugin-annotations:cut,2,plugin-annotations:fromFabric</tspan></text>
  </g></g>
</svg>)svg";

TEST(FreeSewing, PartsBecomePiecesOnTheirSewLines) {
  std::vector<std::string> notes;
  const Pattern p = import_freesewing(kParts, kSvg, "tee_parts.json", &notes);
  ASSERT_EQ(p.garments.size(), 1u);
  const Garment& g = p.garments[0];
  EXPECT_EQ(g.name, "tee");
  EXPECT_EQ(g.size, "model38");
  ASSERT_EQ(g.pieces.size(), 3u);
  // The front unfolded about its fold: 40 × 50 cm, y up, counter-clockwise.
  const Piece& front = g.pieces[0];
  EXPECT_EQ(front.name, "front");
  EXPECT_NEAR(outline_area(front.outline), 40 * 50, 1e-6);
  EXPECT_NEAR(outline_area(front.cut_outline), 42 * 52, 1e-6);
  Eigen::AlignedBox2d box;
  for (const Vec2& v : front.outline) box.extend(v);
  EXPECT_TRUE(box.min().isApprox(Vec2(-20, -50)));
  EXPECT_LT((box.max() - Vec2(20, 0)).norm(), 1e-9);
  ASSERT_EQ(front.notches.size(), 2u);  // the notch and its mirror image
  EXPECT_TRUE(front.notches[0].at_cm.isApprox(Vec2(20, -15)));
  EXPECT_TRUE(front.notches[1].at_cm.isApprox(Vec2(-20, -15)));
  EXPECT_NEAR(std::abs(front.grain_deg), 180.0, 1e-9);  // along the fold line (drawn downwards)
  // The sleeve, cut twice: a right one as drawn and a left one mirrored.
  EXPECT_EQ(g.pieces[1].name, "sleeve right");
  EXPECT_EQ(g.pieces[2].name, "sleeve left");
  EXPECT_GT(outline_area(g.pieces[2].outline), 0);
  EXPECT_NEAR(outline_area(g.pieces[1].outline), outline_area(g.pieces[2].outline), 1e-9);
  EXPECT_NEAR(g.pieces[1].grain_deg, 0.0, 1e-9);  // the grain line points up the sleeve
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("drafted for model38 (chest 90.0 cm, waist 70.0 cm"),
            std::string::npos)
      << notes.back();
}

TEST(FreeSewing, BadFilesAreRefusedByPlace) {
  const auto error = [](std::string_view parts, std::string_view svg = "") {
    return test::error_message([&] { import_freesewing(parts, svg, "f_parts.json"); });
  };
  EXPECT_NE(error(R"({"design": "x", "parts": {}})").find("a non-empty object of parts"),
            std::string::npos);
  EXPECT_NE(error(R"({"design": "x", "parts": {"x.a": {"paths": {"seam": [
      {"type": "move", "to": [0, 0]}, {"type": "spline", "to": [1, 1]}]}}}})")
                .find("unknown path operation 'spline'"),
            std::string::npos);
  EXPECT_NE(error(R"({"design": "x", "parts": {"x.a": {"paths": {"seam": [
      {"type": "move", "to": [0, 1e300]}]}}}})")
                .find("/parts/x.a/paths/seam/0/to"),
            std::string::npos);
  EXPECT_NE(error(kParts, "<svg><g id='a'>").find("the SVG beside it does not parse"),
            std::string::npos);
  EXPECT_FALSE(looks_like_freesewing("{\"format\": \"toile-pattern\"}"));
  EXPECT_FALSE(looks_like_freesewing("not json"));
  EXPECT_TRUE(looks_like_freesewing(kParts));
}

// The shared FreeSewing drafts (../shared/data/patterns/freesewing): every
// part, cut counts and folds as their SVGs say.
TEST(FreeSewing, TheSharedDraftsReadWhole) {
  const auto dir = test::shared_data() / "patterns" / "freesewing";
  if (test::shared_data().empty()) GTEST_SKIP() << "no ../shared/data";
  struct SharedDraft {
    const char* file;
    std::vector<std::string> pieces;
  };
  const SharedDraft all[] = {
      {"teagan_cisFemaleAdult34_parts.json", {"front", "back", "sleeve right", "sleeve left"}},
      {"teagan_cisMaleAdult42_parts.json", {"front", "back", "sleeve right", "sleeve left"}},
      {"aaron_cisMaleAdult42_parts.json",
       {"front", "back", "armBinding right", "armBinding left", "neckBinding"}},
      {"penelope_cisFemaleAdult34_parts.json", {"back right", "back left", "front", "waistband"}},
      {"titan_cisMaleAdult42_parts.json", {"back right", "back left", "front right", "front left"}},
  };
  for (const SharedDraft& e : all) {
    SCOPED_TRACE(e.file);
    std::vector<std::string> notes;
    const Pattern p = load_freesewing(dir / e.file, &notes);
    ASSERT_EQ(p.garments.size(), 1u);
    std::vector<std::string> names;
    for (const Piece& piece : p.garments[0].pieces) {
      names.push_back(piece.name);
      EXPECT_GT(outline_area(piece.outline), 0) << piece.name;
      if (!piece.cut_outline.empty()) {
        // The 10 mm seam allowance: the cut line encloses more.
        EXPECT_GT(outline_area(piece.cut_outline), outline_area(piece.outline)) << piece.name;
      }
    }
    EXPECT_EQ(names, e.pieces);
  }
  // Teagan's front is drafted as a half 265.5 mm wide (women's 34): unfolded, 53.1 cm.
  const Piece front =
      load_freesewing(dir / "teagan_cisFemaleAdult34.svg", nullptr).garments[0].pieces[0];
  Eigen::AlignedBox2d box;
  for (const Vec2& v : front.outline) box.extend(v);
  EXPECT_NEAR(box.sizes().x(), 53.1, 1e-6);
}

}  // namespace
}  // namespace toile
