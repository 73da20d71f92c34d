#include "toile/pattern/garmentcode.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/pattern_json.hpp"

namespace toile {
namespace {

namespace fs = std::filesystem;

const Piece& piece_named(const Garment& g, const std::string& name) {
  const Piece* p = g.find_piece(name);
  if (!p) throw std::runtime_error("no piece " + name);
  return *p;
}

std::string garmentcode_error(std::string_view text) {
  return test::error_message([&] { import_garmentcode(text, "gc.json"); });
}

// The outline's bounding box: {lowest x and y, highest x and y}.
std::pair<Vec2, Vec2> bounds(const std::vector<Vec2>& outline) {
  Vec2 lo = outline[0], hi = outline[0];
  for (const Vec2& v : outline) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  return {lo, hi};
}

void expect_points(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR((got[i] - want[i]).norm(), 0.0, 1e-12) << "point " << i;
  }
}

// Millimetres (units_in_meter 1000). "front" is a 10 cm square, counter-
// clockwise, whose bottom edge is a quadratic with relative control point
// (0.5, −0.2), i.e. (5, −2) cm, bulging down. "back" is the same square
// drawn clockwise.
constexpr std::string_view kSquares = R"({
  "pattern": {
    "panels": {
      "front": {
        "translation": [0, 0, 100], "rotation": [0, 0, 0],
        "vertices": [[0, 0], [100, 0], [100, 100], [0, 100]],
        "edges": [
          {"endpoints": [0, 1], "curvature": {"type": "quadratic", "params": [[0.5, -0.2]]}},
          {"endpoints": [1, 2]}, {"endpoints": [2, 3]}, {"endpoints": [3, 0]}]
      },
      "back": {
        "translation": [0, 0, -100], "rotation": [0, 0, 0],
        "vertices": [[0, 0], [0, 100], [100, 100], [100, 0]],
        "edges": [{"endpoints": [0, 1]}, {"endpoints": [1, 2]}, {"endpoints": [2, 3]},
                  {"endpoints": [3, 0]}]
      }
    },
    "stitches": [
      [{"panel": "front", "edge": 1}, {"panel": "back", "edge": 2}],
      [{"panel": "front", "edge": 3}, {"panel": "back", "edge": 0}, "right_wrong"],
      [{"panel": "back", "edge": 1}, {"panel": "back", "edge": 3}],
      [{"panel": "front", "edge": 2}, {"panel": "front", "edge": 0}]
    ]
  },
  "properties": {"units_in_meter": 1000, "curvature_coords": "relative"}
})";

TEST(GarmentCode, ImportsASyntheticPatternAsComputedByHand) {
  const Pattern p = import_garmentcode(kSquares, "some/dir/squares_specification.json");
  ASSERT_EQ(p.garments.size(), 1u);
  const Garment& g = p.garments[0];
  EXPECT_EQ(g.name, "squares");
  ASSERT_EQ(g.pieces.size(), 2u);
  EXPECT_EQ(g.pieces[0].name, "front");  // file order
  EXPECT_EQ(g.pieces[1].name, "back");

  // The quadratic B(t) = (1−t)²·p0 + 2(1−t)t·c + t²·p2 with p0 = (0, 0),
  // c = (5, −2), p2 = (10, 0) is (10t, −4t(1−t)). |B''| = 2|p0 − 2c + p2| = 8,
  // so the 0.05 cm tolerance needs n ≥ √(8 / (8 · 0.05)) = 4.47: 5 segments.
  const Piece& front = piece_named(g, "front");
  expect_points(
      front.outline,
      {{0, 0}, {2, -0.64}, {4, -0.96}, {6, -0.96}, {8, -0.64}, {10, 0}, {10, 10}, {0, 10}});
  EXPECT_EQ(front.edges, (std::vector<NamedEdge>{
                             {"e0", {0, 5}}, {"e1", {5, 6}}, {"e2", {6, 7}}, {"e3", {7, 0}}}));
  EXPECT_EQ(front.side, PieceSide::kFront);
  EXPECT_EQ(*front.translation_cm, Vec3(0, 0, 10));
  EXPECT_EQ(*front.rotation_deg, Vec3(0, 0, 0));

  // The clockwise back is reversed, vertex 0 kept first: (0,0) (10,0)
  // (10,10) (0,10). Its edge 0, (0,0)→(0,10), now runs 3→0; edge 1,
  // (0,10)→(10,10), runs 2→3; edge 2 runs 1→2; edge 3 runs 0→1.
  const Piece& back = piece_named(g, "back");
  expect_points(back.outline, {{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  EXPECT_EQ(back.edges, (std::vector<NamedEdge>{
                            {"e0", {3, 0}}, {"e1", {2, 3}}, {"e2", {1, 2}}, {"e3", {0, 1}}}));
  EXPECT_EQ(back.side, PieceSide::kBack);
  EXPECT_EQ(*back.translation_cm, Vec3(0, 0, -10));
  EXPECT_EQ(g.placed_for, "garment_pattern_generator");  // its top is 10 cm up, by a pelvis

  // GarmentCode sews a's start to b's end; right_wrong and each reversed
  // panel flip that.
  ASSERT_EQ(g.seams.size(), 4u);
  EXPECT_EQ(g.seams[0], (Seam{"front.e1-back.e2", {"front", {5, 6}}, {"back", {1, 2}}, true}));
  EXPECT_EQ(g.seams[1], (Seam{"front.e3-back.e0", {"front", {7, 0}}, {"back", {3, 0}}, false}));
  EXPECT_EQ(g.seams[2], (Seam{"back.e1-back.e3", {"back", {2, 3}}, {"back", {0, 1}}, false}));
  EXPECT_EQ(g.seams[3], (Seam{"front.e2-front.e0", {"front", {6, 7}}, {"front", {0, 5}}, false}));
  // Seam 0 joins (10, 0) to (10, 0) as in the file (front e1 starts there,
  // back e2 ends there): with same_direction the two span starts meet.
  EXPECT_EQ(front.outline[5], Vec2(10, 0));
  EXPECT_EQ(back.outline[1], Vec2(10, 0));
}

TEST(GarmentCode, CircleArcsBulgeToTheRightWhenRightIsSet) {
  // Millimetres. Each panel is a straight edge (0,0)→(w,0) closed by an arc
  // back to (0,0), heading −x: "right" of that direction is +y.
  const std::string text = R"({
    "pattern": {"panels": {
      "dome": {"vertices": [[0, 0], [100, 0]],
               "edges": [{"endpoints": [0, 1]},
                         {"endpoints": [1, 0],
                          "curvature": {"type": "circle", "params": [50, 0, 1]}}]},
      "bowl": {"vertices": [[0, 0], [100, 0]],
               "edges": [{"endpoints": [0, 1]},
                         {"endpoints": [1, 0],
                          "curvature": {"type": "circle", "params": [50, false, false]}}]},
      "arch": {"vertices": [[0, 0], [60, 0]],
               "edges": [{"endpoints": [0, 1]},
                         {"endpoints": [1, 0],
                          "curvature": {"type": "circle", "params": [50, 1, 1]}}]}
    }, "stitches": []},
    "properties": {"units_in_meter": 1000}
  })";
  const Garment g = import_garmentcode(text, "arcs.json").garments[0];
  const auto extent = [](const Piece& p) {
    const auto [lo, hi] = bounds(p.outline);
    return std::pair(lo.y(), hi.y());
  };
  // dome: a half disc of radius 5 cm (radius in mm, scaled) above the
  // x axis, counter-clockwise as drawn; area π·5²/2.
  const Piece& dome = piece_named(g, "dome");
  for (std::size_t i = 2; i < dome.outline.size(); ++i) {
    EXPECT_NEAR((dome.outline[i] - Vec2(5, 0)).norm(), 5.0, 1e-9);
  }
  EXPECT_NEAR(extent(dome).second, 5.0, 0.05);
  EXPECT_NEAR(extent(dome).first, 0.0, 1e-12);
  EXPECT_NEAR(outline_area(dome.outline), std::numbers::pi * 25 / 2, 0.05 * 5 * std::numbers::pi);
  EXPECT_EQ(dome.edges[0].span, (OutlineSpan{0, 1}));
  // bowl: right = 0 puts the arc below, which makes the panel clockwise:
  // reversed, so edge 0 runs from the last point, (10, 0), to (0, 0).
  const Piece& bowl = piece_named(g, "bowl");
  EXPECT_NEAR(extent(bowl).first, -5.0, 0.05);
  EXPECT_NEAR(extent(bowl).second, 0.0, 1e-12);
  const int m = static_cast<int>(bowl.outline.size());
  EXPECT_EQ(bowl.edges[0].span, (OutlineSpan{m - 1, 0}));
  EXPECT_EQ(bowl.outline[static_cast<std::size_t>(m - 1)], Vec2(10, 0));
  EXPECT_GT(outline_area(bowl.outline), 0);
  // arch: the large arc of radius 5 over a 6 cm chord, bulging right (+y),
  // has its centre on that side too, at (3, 4): it rises to y = 9.
  const Piece& arch = piece_named(g, "arch");
  for (std::size_t i = 2; i < arch.outline.size(); ++i) {
    EXPECT_NEAR((arch.outline[i] - Vec2(3, 4)).norm(), 5.0, 1e-9);
  }
  EXPECT_NEAR(extent(arch).second, 9.0, 0.05);
}

TEST(GarmentCode, TheOlderFormatHasOneRelativeQuadraticPoint) {
  // garment_pattern_generator: "curvature": [u, v]; no edge-loop flag.
  const std::string text = R"({
    "pattern": {"panels": {"p": {
      "vertices": [[0, 0], [10, 0], [0, 10]],
      "edges": [{"endpoints": [0, 1], "curvature": [0.5, -0.2]},
                {"endpoints": [1, 2]}, {"endpoints": [2, 0]}],
      "translation": [1, 2, 3], "rotation": [0, 90, 0]}}, "stitches": []},
    "properties": {"curvature_coords": "relative", "units_in_meter": 100}
  })";
  const Piece p = import_garmentcode(text, "old.json").garments[0].pieces[0];
  // The same curve as the synthetic square's bottom edge, in cm.
  expect_points({p.outline.begin(), p.outline.begin() + 6},
                {{0, 0}, {2, -0.64}, {4, -0.96}, {6, -0.96}, {8, -0.64}, {10, 0}});
  EXPECT_EQ(*p.translation_cm, Vec3(1, 2, 3));
  EXPECT_EQ(*p.rotation_deg, Vec3(0, 90, 0));
}

TEST(GarmentCode, SniffsTheFormat) {
  EXPECT_TRUE(looks_like_garmentcode(kSquares));
  Pattern own;
  own.garments = import_garmentcode(kSquares, "s.json").garments;
  EXPECT_FALSE(looks_like_garmentcode(pattern_to_json(own)));
  EXPECT_FALSE(looks_like_garmentcode("{not json"));
  EXPECT_FALSE(looks_like_garmentcode(R"({"pattern": []})"));
  EXPECT_FALSE(looks_like_garmentcode(""));
  EXPECT_FALSE(looks_like_garmentcode(R"({"pattern": {"panels": {"p": [1e999]}}})"));
}

TEST(GarmentCode, ErrorsNameTheJsonPointerAndWhatWasExpected) {
  const auto with_panel = [](const std::string& edges, const std::string& stitches = "[]") {
    return R"({"pattern": {"panels": {"front": {
                 "vertices": [[0,0],[10,0],[10,10],[0,10]], "edges": )" +
           edges + "}}, \"stitches\": " + stitches + "}}";
  };
  const std::string square = R"([{"endpoints": [0,1]}, {"endpoints": [1,2]},
                                 {"endpoints": [2,3]}, {"endpoints": [3,0]}])";
  std::string e = garmentcode_error(with_panel(R"([{"endpoints": [0,1]}, {"endpoints": [1,2]},
                                          {"endpoints": [3,2]}, {"endpoints": [2,0]}])"));
  EXPECT_NE(e.find("gc.json: at /pattern/panels/front/edges/2/endpoints/0: the edge starts at "
                   "vertex 3 but the edge before it ends at vertex 2"),
            std::string::npos)
      << e;
  e = garmentcode_error(with_panel(R"([{"endpoints": [0,1]}, {"endpoints": [1,7]}])"));
  EXPECT_NE(e.find("at /pattern/panels/front/edges/1/endpoints/1: expected the index of one of "
                   "the 4 vertices"),
            std::string::npos)
      << e;
  e = garmentcode_error(
      with_panel(R"([{"endpoints": [0,1], "curvature": {"type": "spline", "params": []}},
                              {"endpoints": [1,2]}, {"endpoints": [2,3]}, {"endpoints": [3,0]}])"));
  EXPECT_NE(e.find("at /pattern/panels/front/edges/0/curvature/type: expected \"quadratic\", "
                   "\"cubic\" or \"circle\", got the string \"spline\""),
            std::string::npos)
      << e;
  e = garmentcode_error(
      with_panel(square, R"([[{"panel": "front", "edge": 0}, {"panel": "sleeve", "edge": 1}]])"));
  EXPECT_NE(e.find("at /pattern/stitches/0/1/panel: no panel is named \"sleeve\""),
            std::string::npos)
      << e;
  e = garmentcode_error(
      with_panel(square, R"([[{"panel": "front", "edge": 0}, {"panel": "front", "edge": 4}]])"));
  EXPECT_NE(e.find("at /pattern/stitches/0/1/edge: expected the index of one of the 4 edges of "
                   "panel 'front'"),
            std::string::npos)
      << e;
  e = garmentcode_error(with_panel(square, R"([[{"panel": "front", "edge": 0}]])"));
  EXPECT_NE(e.find("at /pattern/stitches/0: expected a stitch of exactly two edges (got 1)"),
            std::string::npos)
      << e;
  e = garmentcode_error(R"({"pattern": {"stitches": []}})");
  EXPECT_NE(e.find("at /pattern/panels: missing; expected the panels"), std::string::npos) << e;
  e = garmentcode_error(
      R"({"pattern": {"panels": {"a/b": {"vertices": [[0, "x"], [1, 1]], "edges": []}}}})");
  EXPECT_NE(e.find("at /pattern/panels/a~1b/vertices/0/1: expected a number, got the string \"x\""),
            std::string::npos)
      << e;
  e = garmentcode_error(R"({"pattern": {"panels": {}}, "properties": {"units_in_meter": 0}})");
  EXPECT_NE(e.find("at /properties/units_in_meter: expected a positive number"), std::string::npos)
      << e;
  // A syntax error: the missing value after "panels": is at byte 24.
  e = garmentcode_error(R"({"pattern": {"panels": }})");
  EXPECT_NE(e.find("gc.json: byte 24: malformed JSON"), std::string::npos) << e;
  // A number beyond a double's range, found at byte 53 (Python: text.find + 1).
  e = garmentcode_error(R"({"pattern": {"panels": {"p": {"vertices": [[0, 0], [1e400, 0]]}}}})");
  EXPECT_NE(e.find("gc.json: byte 53: malformed JSON: number overflow"), std::string::npos) << e;
}

// ---- the real files --------------------------------------------------------

struct Expected {
  const char* file;  ///< under patterns/
  std::size_t panels, stitches;
};

// GarmentCode: the counts the data README gives. garment_pattern_generator:
// counted from the JSON with Python (len(d["pattern"]["panels"]) and
// len(d["pattern"]["stitches"]) after json.load).
constexpr Expected kFiles[] = {
    {"garmentcode/shirt_mean_specification.json", 8, 18},
    {"garmentcode/dress_pencil_specification.json", 6, 23},
    {"garmentcode/flare_skirt_specification.json", 4, 6},
    {"garmentcode/hoody_mean_specification.json", 6, 12},
    {"garmentcode/js_mean_all_specification.json", 12, 57},
    {"garment_pattern_generator/basic_tee/tee.json", 6, 12},
    {"garment_pattern_generator/combos/dress_sleeveless.json", 4, 10},
    {"garment_pattern_generator/pants/pants_straight_sides.json", 4, 6},
    {"garment_pattern_generator/skirts/skirt_2_panels.json", 2, 4},
    {"garment_pattern_generator/skirts/skirt_4_panels.json", 4, 8},
};

// Stitches whose two edges differ by more than 1 cm in the files themselves:
// GarmentCode gathers the longer edge onto the shorter one (its
// StitchingRule matches "projecting" lengths to make gathers), and the
// pencil skirt's back is 1.2 cm longer at the side seams. Lengths (cm) from
// an independent Python evaluation of the curves with 400 samples each.
struct Uneven {
  const char* file;
  std::size_t stitch;
  double length_a, length_b;
};
constexpr Uneven kUneven[] = {
    {"garmentcode/dress_pencil_specification.json", 5, 23.568, 24.780},
    {"garmentcode/dress_pencil_specification.json", 6, 23.568, 24.780},
    {"garmentcode/dress_pencil_specification.json", 14, 28.691, 22.031},
    {"garmentcode/dress_pencil_specification.json", 15, 28.691, 22.031},
    {"garmentcode/dress_pencil_specification.json", 17, 10.641, 8.172},
    {"garmentcode/dress_pencil_specification.json", 18, 5.936, 4.559},
    {"garmentcode/dress_pencil_specification.json", 19, 8.165, 6.270},
    {"garmentcode/dress_pencil_specification.json", 20, 9.644, 7.406},
    {"garmentcode/dress_pencil_specification.json", 21, 5.936, 4.559},
    {"garmentcode/dress_pencil_specification.json", 22, 10.641, 8.172},
    {"garmentcode/flare_skirt_specification.json", 4, 45.877, 42.167},
    {"garmentcode/js_mean_all_specification.json", 3, 23.568, 25.960},
    {"garmentcode/js_mean_all_specification.json", 8, 23.568, 25.960},
};

fs::path patterns_dir() {
  const fs::path data = test::shared_data();
  return data.empty() ? fs::path() : data / "patterns";
}

#define SKIP_WITHOUT_DATA()                                                      \
  if (patterns_dir().empty()) {                                                  \
    GTEST_SKIP() << "no shared data at " TOILE_SHARED_DATA                       \
                    " (the GarmentCode files live in ../shared/data/patterns/)"; \
  }

TEST(GarmentCodeFiles, EveryFileIsListed) {
  SKIP_WITHOUT_DATA();
  std::set<std::string> listed, found;
  for (const Expected& e : kFiles) listed.insert(e.file);
  for (const char* dir : {"garmentcode", "garment_pattern_generator"}) {
    for (const auto& entry : fs::recursive_directory_iterator(patterns_dir() / dir)) {
      if (entry.path().extension() == ".json") {
        found.insert(fs::relative(entry.path(), patterns_dir()).generic_string());
      }
    }
  }
  EXPECT_EQ(found, listed);
}

bool near(const Vec2& a, const Vec2& b) {
  return (a - b).norm() < 1e-9;
}

TEST(GarmentCodeFiles, ImportWithTheirPanelsAndStitches) {
  SKIP_WITHOUT_DATA();
  for (const Expected& ex : kFiles) {
    SCOPED_TRACE(ex.file);
    const fs::path path = patterns_dir() / ex.file;
    const Pattern pattern = load_garmentcode(path);
    ASSERT_EQ(pattern.garments.size(), 1u);
    const Garment& g = pattern.garments[0];
    EXPECT_EQ(g.pieces.size(), ex.panels);
    ASSERT_EQ(g.seams.size(), ex.stitches);
    // Each dataset's own frame: GarmentCode's bodies stand on y = 0, GPG's
    // SMPL template has its pelvis at the origin.
    EXPECT_EQ(g.placed_for, std::string_view(ex.file).starts_with("garmentcode/")
                                ? "garmentcode"
                                : "garment_pattern_generator");

    // The file itself, read independently, for where each stitch's ends are.
    const nlohmann::json raw = nlohmann::json::parse(read_file(path.string()));
    const double cm = 100.0 / raw["properties"]["units_in_meter"].get<double>();
    const auto corner = [&](const std::string& panel, int edge, int end) {
      const auto& pn = raw["pattern"]["panels"][panel];
      const int v = pn["edges"][edge]["endpoints"][end].get<int>();
      return Vec2(pn["vertices"][v][0].get<double>() * cm, pn["vertices"][v][1].get<double>() * cm);
    };

    for (const Piece& p : g.pieces) {
      SCOPED_TRACE(p.name);
      EXPECT_GT(outline_area(p.outline), 0.0);  // counter-clockwise
      const auto [lo, hi] = bounds(p.outline);
      const Vec2 size = hi - lo;
      EXPECT_GT(size.minCoeff(), 0.5);
      EXPECT_LT(size.maxCoeff(), 150.0);
      if (p.name.find("skirt") != std::string::npos ||
          std::string(ex.file).find("skirts/") != std::string::npos) {
        EXPECT_GE(size.x(), 20.0);
        EXPECT_LE(size.x(), 120.0);
      }
      EXPECT_TRUE(p.translation_cm && p.rotation_deg);
      EXPECT_EQ(p.edges.size(), raw["pattern"]["panels"][p.name]["edges"].size());
    }

    for (std::size_t k = 0; k < g.seams.size(); ++k) {
      SCOPED_TRACE("stitch " + std::to_string(k));
      const Seam& s = g.seams[k];
      const auto& st = raw["pattern"]["stitches"][k];
      const std::string pa = st[0]["panel"], pb = st[1]["panel"];
      const int ea = st[0]["edge"], eb = st[1]["edge"];
      const bool right_wrong = st.size() == 3 && st[2] == "right_wrong";
      // The seam joins the named edges' spans.
      const Piece& a = piece_named(g, pa);
      const Piece& b = piece_named(g, pb);
      EXPECT_EQ(s.a, (SeamSide{pa, a.edges[static_cast<std::size_t>(ea)].span}));
      EXPECT_EQ(s.b, (SeamSide{pb, b.edges[static_cast<std::size_t>(eb)].span}));
      // The ends that meet are the ones that met in the file: a's start
      // with b's end and a's end with b's start (both starts and both ends
      // for right_wrong), whichever way each outline now runs.
      const Vec2 a0 = corner(pa, ea, 0), a1 = corner(pa, ea, 1);
      const Vec2 b0 = corner(pb, eb, 0), b1 = corner(pb, eb, 1);
      const Vec2 a_from = a.outline[static_cast<std::size_t>(s.a.span.from)];
      const Vec2 a_to = a.outline[static_cast<std::size_t>(s.a.span.to)];
      const Vec2 b_from = b.outline[static_cast<std::size_t>(s.b.span.from)];
      const Vec2 b_to = b.outline[static_cast<std::size_t>(s.b.span.to)];
      const Vec2 meets_a_from = s.same_direction ? b_from : b_to;
      const Vec2 meets_a_to = s.same_direction ? b_to : b_from;
      const Vec2 partner_a0 = right_wrong ? b0 : b1, partner_a1 = right_wrong ? b1 : b0;
      const bool kept = near(a_from, a0) && near(a_to, a1);
      const bool turned = near(a_from, a1) && near(a_to, a0);
      ASSERT_TRUE(kept || turned);
      EXPECT_TRUE(near(meets_a_from, kept ? partner_a0 : partner_a1));
      EXPECT_TRUE(near(meets_a_to, kept ? partner_a1 : partner_a0));
      // Both sides have the length they have in the file.
      const SeamCheck c = check_seam(g, s);
      const Uneven* uneven = nullptr;
      for (const Uneven& u : kUneven) {
        if (u.file == std::string(ex.file) && u.stitch == k) uneven = &u;
      }
      if (uneven) {
        // Chords are shorter than their arcs: flattening at 0.05 cm takes
        // 0.04 cm off the flare skirt's 42 cm waist arc of radius 17.9 cm.
        EXPECT_NEAR(c.length_a_cm, uneven->length_a, 0.1);
        EXPECT_NEAR(c.length_b_cm, uneven->length_b, 0.1);
      } else {
        EXPECT_LE(c.mismatch_cm(), 1.0);
      }
    }
  }
}

TEST(GarmentCodeFiles, TheFlareSkirtIsAnAnnularSector) {
  SKIP_WITHOUT_DATA();
  // skirt_front: a waist arc of radius r = 17.8962 and a hem arc of radius
  // R = 58.4376 (their chords, 33.068 and 107.979, both subtend 135°), about
  // one centre (16, 6.8486): cy = √(r² − 16.5339²) from the waist chord at
  // y = 0, the same as √(R² − 53.9893²) − 15.5145 from the hem's. With
  // `right` as the sweep the hem bulges down and the waist into the panel:
  // area (135°/360°)·π(R² − r²) = 3645.84 cm², lowest point cy − R = −51.589,
  // highest the waist corners at y = 0. The other reading of `right` would
  // make a self-crossing outline of area −1457.5.
  const Garment g =
      load_garmentcode(patterns_dir() / "garmentcode/flare_skirt_specification.json").garments[0];
  const Piece& front = piece_named(g, "skirt_front");
  EXPECT_NEAR(outline_area(front.outline), 3645.84, 10.0);  // chords: ≤ 0.05 cm × 180 cm of arc
  const auto [lo, hi] = bounds(front.outline);
  EXPECT_NEAR(lo.y(), -51.589, 0.05);
  EXPECT_NEAR(hi.y(), 0.0, 1e-9);
  // The back is drawn clockwise (it faces the other way) and comes out the
  // same shape, reversed.
  const Piece& back = piece_named(g, "skirt_back");
  EXPECT_NEAR(outline_area(back.outline), 3645.84, 10.0);
  EXPECT_EQ(front.side, PieceSide::kFront);
  EXPECT_EQ(back.side, PieceSide::kBack);
}

TEST(GarmentCodeFiles, UnitsAreConvertedToCentimetres) {
  SKIP_WITHOUT_DATA();
  // tee.json has units_in_meter 300: its front is 130 units wide, 43.3 cm.
  const Garment g =
      load_garmentcode(patterns_dir() / "garment_pattern_generator/basic_tee/tee.json").garments[0];
  const Piece& front = piece_named(g, "front");
  const auto [lo, hi] = bounds(front.outline);
  EXPECT_NEAR(hi.x() - lo.x(), 43.3, 0.1);
}

TEST(GarmentCodeFiles, ImportedPatternsRoundTripThroughToileJson) {
  SKIP_WITHOUT_DATA();
  for (const Expected& ex : kFiles) {
    SCOPED_TRACE(ex.file);
    const Pattern p = load_garmentcode(patterns_dir() / ex.file);
    EXPECT_EQ(parse_pattern_json(pattern_to_json(p), "mem"), p);
  }
}

}  // namespace
}  // namespace toile
