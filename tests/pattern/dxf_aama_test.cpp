#include "toile/pattern/dxf_aama.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/pattern/dxf_document.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile {
namespace {

// A DXF-AAMA text built group by group, as a CAD system writes one.
class Dxf {
 public:
  Dxf& g(int code, const std::string& value) {
    text_ += std::to_string(code) + "\n" + value + "\n";
    return *this;
  }
  Dxf& num(int code, double v) {
    char t[40];
    std::snprintf(t, sizeof t, "%.6f", v);
    return g(code, t);
  }
  Dxf& begin_blocks() { return g(0, "SECTION").g(2, "BLOCKS"); }
  Dxf& block(const std::string& name) { return g(0, "BLOCK").g(8, "0").g(2, name).g(70, "0"); }
  Dxf& end_block() { return g(0, "ENDBLK"); }
  Dxf& end_section() { return g(0, "ENDSEC"); }
  Dxf& text(const std::string& layer, const std::string& value) {
    return g(0, "TEXT").g(8, layer).num(10, 0).num(20, 0).g(1, value);
  }
  Dxf& polyline(const std::string& layer, const std::vector<Vec2>& points, bool closed) {
    g(0, "POLYLINE").g(8, layer).g(66, "1").g(70, closed ? "1" : "0");
    for (const Vec2& p : points) g(0, "VERTEX").g(8, layer).num(10, p.x()).num(20, p.y());
    return g(0, "SEQEND");
  }
  Dxf& point(const std::string& layer, const Vec2& p) {
    return g(0, "POINT").g(8, layer).num(10, p.x()).num(20, p.y());
  }
  Dxf& line(const std::string& layer, const Vec2& a, const Vec2& b) {
    return g(0, "LINE").g(8, layer).num(10, a.x()).num(20, a.y()).num(11, b.x()).num(21, b.y());
  }
  // The ENTITIES section with the style's annotation.
  Dxf& style(const std::string& units, const std::string& sample_size = "M") {
    g(0, "SECTION").g(2, "ENTITIES").text("1", "Style Name: TEST STYLE");
    if (!units.empty()) text("1", "Units: " + units);
    return text("1", "Sample Size: " + sample_size).end_section().g(0, "EOF");
  }
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

// A 400 × 600 mm front: its boundary in three open segments that meet at
// turn points (one reversed, as Gerber writes them), with notches, grain,
// an internal line and a drill hole.
Dxf& front_block(Dxf& d, const std::string& size) {
  d.block("FRONT_" + size).text("1", "Piece Name: FRONT").text("1", "Size: " + size);
  d.text("1", "Quantity: 1,1").text("1", "Material: SHELL").text("2", "# 1");
  d.polyline("1", {{0, 0}, {400, 0}, {400, 300}}, false);
  d.polyline("1", {{0, 600}, {200, 620}, {400, 600}, {400, 300}}, false);  // reversed
  d.polyline("1", {{0, 600}, {0, 0}}, false);
  for (const Vec2& t : {Vec2(0, 0), Vec2(400, 0), Vec2(400, 600), Vec2(0, 600)}) d.point("2", t);
  d.point("4", {400, 150}).num(50, 180.0);
  d.point("81", {200, 0}).num(50, 90.0).num(30, 4.0);
  d.line("7", {200, 100}, {200, 500});
  d.polyline("8", {{100, 300}, {300, 300}}, false);
  d.point("13", {200, 400});
  return d.end_block();
}

TEST(DxfAama, ReadsAPieceFromItsLayers) {
  Dxf d;
  d.begin_blocks();
  front_block(d, "M").end_section().style("METRIC");
  const DxfPattern p = parse_dxf_aama(d.str(), "t.dxf");
  EXPECT_EQ(p.style, "TEST STYLE");
  EXPECT_EQ(p.units, "mm");
  EXPECT_EQ(p.units_stated, "METRIC");
  EXPECT_TRUE(p.notes.empty()) << p.notes.front();
  ASSERT_EQ(p.sizes.size(), 1u);
  const Garment& g = p.sizes[0];
  EXPECT_EQ(g.name, "TEST STYLE");
  EXPECT_EQ(g.size, "M");
  ASSERT_EQ(g.pieces.size(), 1u);
  const Piece& f = g.pieces[0];
  EXPECT_EQ(f.name, "FRONT");
  EXPECT_EQ(f.material, "SHELL");
  EXPECT_EQ(f.quantity, 1);
  EXPECT_EQ(f.quantity_mirrored, 1);
  // The chained boundary in cm, counter-clockwise, the closing point once:
  // 0,0 → 40,0 → 40,30 → 40,60 → 20,62 → 0,60.
  ASSERT_EQ(f.outline.size(), 6u);
  EXPECT_GT(outline_area(f.outline), 0);
  EXPECT_NEAR(std::abs(outline_area(f.outline)), 40 * 60 + 0.5 * 40 * 2, 1e-9);
  std::set<std::pair<double, double>> corners;
  for (const NamedEdge& e : f.edges) {
    corners.insert({f.outline[static_cast<std::size_t>(e.span.from)].x(),
                    f.outline[static_cast<std::size_t>(e.span.from)].y()});
  }
  // Four turn points: four edges, between the corners (the curve points
  // 40,30 and 20,62 are not ends).
  EXPECT_EQ(f.edges.size(), 4u);
  EXPECT_EQ(corners, (std::set<std::pair<double, double>>{{0, 0}, {40, 0}, {40, 60}, {0, 60}}));
  ASSERT_EQ(f.notches.size(), 2u);
  EXPECT_EQ(f.notches[0].kind, NotchKind::kSlit);
  EXPECT_TRUE(f.notches[0].at_cm.isApprox(Vec2(40, 15)));
  EXPECT_DOUBLE_EQ(f.notches[0].angle_deg, 180);
  EXPECT_EQ(f.notches[1].kind, NotchKind::kCastle);
  EXPECT_NEAR(f.notches[1].depth_cm, 0.4, 1e-12);
  EXPECT_NEAR(f.grain_deg, 0.0, 1e-12);  // the grain line runs up the piece
  ASSERT_EQ(f.internal_lines.size(), 1u);
  EXPECT_TRUE(f.internal_lines[0][1].isApprox(Vec2(30, 30)));
  ASSERT_EQ(f.drill_holes.size(), 1u);
  EXPECT_TRUE(f.drill_holes[0].isApprox(Vec2(20, 40)));
  EXPECT_TRUE(f.cut_outline.empty());
}

TEST(DxfAama, EachSizeIsAGarmentAndTheUnitsAreChecked) {
  Dxf d;
  d.begin_blocks();
  front_block(d, "S");
  front_block(d, "M").end_section().style("ENGLISH");
  // 400 "inches" is no garment; 400 mm is.
  const DxfPattern p = parse_dxf_aama(d.str(), "t.dxf");
  EXPECT_EQ(p.units, "mm");
  ASSERT_EQ(p.notes.size(), 1u);
  EXPECT_NE(p.notes[0].find("the file says ENGLISH"), std::string::npos) << p.notes[0];
  ASSERT_EQ(p.sizes.size(), 2u);
  EXPECT_EQ(p.sizes[0].size, "S");
  EXPECT_EQ(p.sizes[1].size, "M");
  EXPECT_EQ(p.sample_size, "M");

  // A 16 × 24 inch piece is read in inches as stated.
  Dxf inches;
  inches.begin_blocks().block("P").text("1", "Piece Name: P");
  inches.polyline("1", {{0, 0}, {16, 0}, {16, 24}, {0, 24}}, true).end_block().end_section();
  inches.style("ENGLISH");
  const DxfPattern q = parse_dxf_aama(inches.str(), "t.dxf");
  EXPECT_EQ(q.units, "in");
  EXPECT_TRUE(q.notes.empty());
  EXPECT_NEAR(outline_area(q.sizes[0].pieces[0].outline), 16 * 24 * 2.54 * 2.54, 1e-9);
}

TEST(DxfAama, AHalfPieceIsUnfoldedAboutItsMirrorLine) {
  // The left half of a 40 × 60 cm back, folded along x = 20 cm.
  Dxf d;
  d.begin_blocks().block("BACK").text("1", "Piece Name: BACK");
  d.polyline("1", {{0, 0}, {200, 0}, {200, 600}, {50, 600}, {0, 550}}, true);
  d.line("6", {200, 600}, {200, 0});
  d.point("4", {0, 300}).num(50, 180.0);
  d.point("13", {100, 400});
  d.point("13", {200, 100});  // on the fold: once
  d.end_block().end_section().style("METRIC");
  const Piece b = parse_dxf_aama(d.str(), "t.dxf").sizes[0].pieces[0];
  // 40 × 60 less both corners' triangles (5 × 5 cm / 2 each).
  EXPECT_NEAR(outline_area(b.outline), 40 * 60 - 2 * 12.5, 1e-9);
  Eigen::AlignedBox2d box;
  for (const Vec2& v : b.outline) box.extend(v);
  EXPECT_TRUE(box.min().isApprox(Vec2(0, 0)));
  EXPECT_TRUE(box.max().isApprox(Vec2(40, 60)));
  ASSERT_EQ(b.notches.size(), 2u);
  EXPECT_TRUE(b.notches[1].at_cm.isApprox(Vec2(40, 30)));
  EXPECT_NEAR(std::fmod(b.notches[1].angle_deg + 360, 360), 0, 1e-9);  // pointing out, +x
  EXPECT_EQ(b.drill_holes.size(), 3u);
}

TEST(DxfAama, TheSewLineIsTheOutlineAndTheBoundaryTheCutLine) {
  Dxf d;
  d.begin_blocks().block("P").text("1", "Piece Name: P");
  d.polyline("1", {{0, 0}, {420, 0}, {420, 620}, {0, 620}, {0, 0}}, false);  // closed by its ends
  d.polyline("14", {{10, 10}, {410, 10}, {410, 610}, {10, 610}}, true);
  d.end_block().end_section().style("METRIC");
  const Piece p = parse_dxf_aama(d.str(), "t.dxf").sizes[0].pieces[0];
  EXPECT_NEAR(outline_area(p.outline), 40 * 60, 1e-9);
  EXPECT_NEAR(outline_area(p.cut_outline), 42 * 62, 1e-9);
}

TEST(DxfAama, TextInGbkIsReadAsUtf8) {
  // 后片 (back piece) in GBK, with no $DWGCODEPAGE, as ET2005 writes it.
  const std::string gbk_back = "\xba\xf3\xc6\xac";
  Dxf d;
  d.begin_blocks().block(gbk_back + "-M").text("1", "Piece Name: " + gbk_back);
  d.polyline("1", {{0, 0}, {400, 0}, {400, 600}, {0, 600}}, true).end_block().end_section();
  d.style("METRIC");
  const DxfPattern p = parse_dxf_aama(d.str(), "t.dxf");
  EXPECT_EQ(p.encoding, "GBK");
  EXPECT_EQ(p.sizes[0].pieces[0].name, "\xe5\x90\x8e\xe7\x89\x87");  // 后片 in UTF-8
}

std::string dxf_error(const std::string& text) {
  return test::error_message([&] { parse_dxf_aama(text, "bad.dxf"); });
}

TEST(DxfAama, MalformedFilesAreRefusedWithTheFileAndLine) {
  Dxf good;
  good.begin_blocks();
  front_block(good, "M").end_section().style("METRIC");
  const std::string& text = good.str();
  // Truncated in the middle of the block.
  EXPECT_NE(dxf_error(text.substr(0, text.size() / 3)).find("bad.dxf:"), std::string::npos);
  EXPECT_NE(dxf_error(text.substr(0, text.size() / 3)).find("truncated"), std::string::npos)
      << dxf_error(text.substr(0, text.size() / 3));
  // A code that is not a number.
  EXPECT_NE(dxf_error("  0\nSECTION\nabc\nBLOCKS\n").find("bad.dxf:3: expected a group code"),
            std::string::npos);
  // A coordinate that is not a number.
  Dxf nan_point;
  nan_point.begin_blocks().block("P").g(0, "POLYLINE").g(8, "1").g(66, "1").g(70, "1");
  nan_point.g(0, "VERTEX").g(8, "1").g(10, "nan").g(20, "0").g(0, "SEQEND").end_block();
  nan_point.end_section().style("METRIC");
  EXPECT_NE(dxf_error(nan_point.str()).find("should be a number, found 'nan'"), std::string::npos)
      << dxf_error(nan_point.str());
  // A boundary that does not close.
  Dxf open;
  open.begin_blocks().block("P").polyline("1", {{0, 0}, {400, 0}, {400, 600}}, false);
  open.polyline("1", {{390, 600}, {0, 600}, {0, 10}}, false).end_block().end_section();
  open.style("METRIC");
  EXPECT_NE(dxf_error(open.str()).find("block 'P': the boundary does not close"), std::string::npos)
      << dxf_error(open.str());
  // A block with no boundary.
  Dxf none;
  none.begin_blocks().block("LABEL").text("1", "Piece Name: X").end_block().end_section();
  none.style("METRIC");
  EXPECT_NE(dxf_error(none.str()).find("bad.dxf:5: block 'LABEL' has no boundary"),
            std::string::npos)
      << dxf_error(none.str());
  // No blocks at all (a plain DXF drawing).
  Dxf plain;
  plain.g(0, "SECTION").g(2, "ENTITIES").line("1", {0, 0}, {1, 1}).end_section().g(0, "EOF");
  EXPECT_NE(dxf_error(plain.str()).find("no piece blocks"), std::string::npos);
  // A billion vertices claimed.
  Dxf huge;
  huge.begin_blocks().block("P").g(0, "LWPOLYLINE").g(8, "1").g(90, "1000000000");
  huge.end_block().end_section().style("METRIC");
  EXPECT_NE(dxf_error(huge.str()).find("claiming 1000000000 vertices"), std::string::npos)
      << dxf_error(huge.str());
  EXPECT_NE(dxf_error("AutoCAD Binary DXF\r\n\x1a").find("a binary DXF"), std::string::npos);
  EXPECT_NE(dxf_error("").find("bad.dxf: empty"), std::string::npos);
}

// ---- writing ------------------------------------------------------------------

std::set<int> edge_ends(const Piece& p) {
  std::set<int> ends;
  for (const NamedEdge& e : p.edges) ends.insert({e.span.from, e.span.to});
  return ends;
}

void expect_same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                        const std::string& what, double tolerance_cm) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_LE((a[k] - b[k]).norm(), tolerance_cm) << what << " point " << k;
  }
}

// The pieces' shapes and marks, to `tolerance_cm`.
void expect_same_geometry(const Garment& a, const Garment& b, double tolerance_cm) {
  EXPECT_EQ(a.size, b.size);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (std::size_t k = 0; k < a.pieces.size(); ++k) {
    const Piece& p = a.pieces[k];
    const Piece& q = b.pieces[k];
    const std::string what = p.name + " (size " + a.size + ")";
    EXPECT_EQ(p.name, q.name);
    expect_same_points(p.outline, q.outline, what + " outline", tolerance_cm);
    expect_same_points(p.cut_outline, q.cut_outline, what + " cut line", tolerance_cm);
    expect_same_points(p.drill_holes, q.drill_holes, what + " drill holes", tolerance_cm);
    ASSERT_EQ(p.internal_lines.size(), q.internal_lines.size()) << what;
    for (std::size_t l = 0; l < p.internal_lines.size(); ++l) {
      expect_same_points(p.internal_lines[l], q.internal_lines[l], what + " internal line",
                         tolerance_cm);
    }
    ASSERT_EQ(p.notches.size(), q.notches.size()) << what;
    for (std::size_t n = 0; n < p.notches.size(); ++n) {
      EXPECT_LE((p.notches[n].at_cm - q.notches[n].at_cm).norm(), tolerance_cm) << what;
      EXPECT_EQ(p.notches[n].kind, q.notches[n].kind) << what;
    }
    EXPECT_NEAR(p.grain_deg, q.grain_deg, 1e-6) << what;
    if (p.cut_outline.empty()) {
      EXPECT_EQ(edge_ends(p), edge_ends(q)) << what;
    }
  }
}

// What DXF-AAMA carries is read back exactly as it was written (the grain
// as an angle of a line, to 1e-9 degrees).
void expect_same_pieces(const Garment& a, const Garment& b) {
  expect_same_geometry(a, b, 0.0);
  if (a.pieces.size() != b.pieces.size()) return;
  for (std::size_t k = 0; k < a.pieces.size(); ++k) {
    const Piece& p = a.pieces[k];
    const Piece& q = b.pieces[k];
    for (std::size_t n = 0; n < std::min(p.notches.size(), q.notches.size()); ++n) {
      EXPECT_DOUBLE_EQ(p.notches[n].angle_deg, q.notches[n].angle_deg);
      EXPECT_EQ(p.notches[n].depth_cm, q.notches[n].depth_cm);
      EXPECT_EQ(p.notches[n].width_cm, q.notches[n].width_cm);
    }
    EXPECT_NEAR(p.grain_deg, q.grain_deg, 1e-9) << p.name;
    EXPECT_EQ(p.quantity, q.quantity);
    EXPECT_EQ(p.quantity_mirrored, q.quantity_mirrored);
    EXPECT_EQ(p.material, q.material);
  }
}

TEST(DxfAama, WhatItWritesReadsBackTheSame) {
  for (const std::string& name : sample_garment_names()) {
    Garment g = make_sample_garment(name);
    g.size = "38";
    g.pieces[0].notches = {{g.pieces[0].outline[1], 45, NotchKind::kT, 0.5, 0.2}};
    g.pieces[0].internal_lines = {{{5, 5}, {6, 7}}};
    g.pieces[0].drill_holes = {{7, 9}};
    g.pieces[0].quantity_mirrored = 1;
    g.pieces[0].material = "shell";
    g.pieces[0].grain_deg = 30;
    std::vector<std::string> dropped;
    const DxfPattern back = parse_dxf_aama(dxf_aama_text({g}, &dropped), name + ".dxf");
    EXPECT_EQ(back.style, g.name);
    EXPECT_EQ(back.units, "mm");
    EXPECT_TRUE(back.notes.empty()) << back.notes.front();
    ASSERT_EQ(back.sizes.size(), 1u);
    expect_same_pieces(g, back.sizes[0]);
    // The seams and the placements are what it cannot hold, and says so.
    ASSERT_FALSE(dropped.empty());
    EXPECT_NE(dropped[0].find(std::to_string(g.seams.size()) + " seam"), std::string::npos);
  }
}

TEST(DxfAama, TheWriterHoldsOneStyleInEachSizeOnce) {
  Garment a = make_sample_garment("tshirt");
  a.size = "S";
  Garment b = a;
  b.size = "M";
  const DxfPattern two = parse_dxf_aama(dxf_aama_text({a, b}), "t.dxf");
  ASSERT_EQ(two.sizes.size(), 2u);
  expect_same_pieces(b, two.sizes[1]);
  Garment c = make_sample_garment("straight_skirt");
  EXPECT_THROW(dxf_aama_text({a, c}), OutputError);
  EXPECT_THROW(dxf_aama_text({a, a}), OutputError);
  EXPECT_THROW(dxf_aama_text({}), OutputError);
  // Sized and unsized together: the unsized would come back in the sample size.
  Garment unsized = a;
  unsized.size.clear();
  EXPECT_THROW(dxf_aama_text({a, unsized}), OutputError);
  // A text that would not read back as it is.
  Garment broken = a;
  broken.pieces[0].name = "front\nleft";
  EXPECT_THROW(dxf_aama_text({broken}), OutputError);
  broken.pieces[0].name = "front ";
  EXPECT_THROW(dxf_aama_text({broken}), OutputError);
  broken = a;
  broken.pieces[0].outline[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(dxf_aama_text({broken}), OutputError);
}

// ---- the shared files (../shared/data/patterns/dxf, MANIFEST.md) --------------

struct SharedFile {
  const char* name;
  std::size_t pieces_per_size, sizes;
  const char* units;  ///< as read
  const char* sample_size;
};

TEST(DxfAama, EverySharedFileReadsAsItsManifestSays) {
  const auto dir = test::shared_data() / "patterns" / "dxf";
  if (test::shared_data().empty()) GTEST_SKIP() << "no ../shared/data";
  const SharedFile files[] = {
      {"clo4_aama_clo-box.dxf", 1, 1, "cm", "M"},  // CLO writes cm whatever it says
      {"clo4_aama_clo2-pattern.dxf", 9, 1, "cm", "M"},
      {"et2005_aama_woman-shirt_GBK.dxf", 5, 1, "mm", "M"},
      {"polypattern11_aama_AMELIA_AZUL_prova.dxf", 4, 1, "mm", "M"},
      {"polypattern11_aama_TATE_prova.dxf", 10, 1, "mm", "S"},
      {"gerber-accumark10_aama_ORILEGWB.DXF", 2, 14, "mm", "36"},
      {"gerber-accumark10_astm_ORILEGWB.DXF", 2, 14, "mm", "36"},
      {"gerber-accumark17_astm_CAP-C40-NOTCH-TYPES.DXF", 1, 1, "in", "12"},
      {"gerber-accumark17_astm_CAP-C61-MIRROR.DXF", 1, 1, "in", "12"},
  };
  for (const SharedFile& f : files) {
    SCOPED_TRACE(f.name);
    const DxfPattern p = load_dxf_aama(dir / f.name);
    EXPECT_EQ(p.units, f.units);
    EXPECT_EQ(p.sample_size, f.sample_size);
    ASSERT_EQ(p.sizes.size(), f.sizes);
    for (const Garment& g : p.sizes) EXPECT_EQ(g.pieces.size(), f.pieces_per_size);
    // Written and read back, every size is the same.
    const DxfPattern back = parse_dxf_aama(dxf_aama_text(p.sizes), "back.dxf");
    ASSERT_EQ(back.sizes.size(), p.sizes.size());
    for (std::size_t s = 0; s < p.sizes.size(); ++s) expect_same_pieces(p.sizes[s], back.sizes[s]);
  }
  // The mirrored half piece (3.24 in square) is unfolded to twice its width.
  const Piece half =
      load_dxf_aama(dir / "gerber-accumark17_astm_CAP-C61-MIRROR.DXF").sizes[0].pieces[0];
  EXPECT_NEAR(outline_area(half.outline), 2 * 3.2352 * 3.2418 * 2.54 * 2.54, 0.01);
  // Eight of TATE's ten pieces have closed sew lines: the outline inside the
  // cut line; the interlining and the collar are cut on their outline.
  const DxfPattern tate = load_dxf_aama(dir / "polypattern11_aama_TATE_prova.dxf");
  int sewn_on_a_sew_line = 0;
  for (const Piece& p : tate.sizes[0].pieces) {
    if (p.cut_outline.empty()) continue;
    ++sewn_on_a_sew_line;
    EXPECT_LT(outline_area(p.outline), 0.98 * outline_area(p.cut_outline)) << p.name;
  }
  EXPECT_EQ(sewn_on_a_sew_line, 8);
}

TEST(DxfAama, TheAamaAndAstmFlavoursOfAStyleGiveTheSamePieces) {
  const auto dir = test::shared_data() / "patterns" / "dxf";
  if (test::shared_data().empty()) GTEST_SKIP() << "no ../shared/data";
  const DxfPattern aama = load_dxf_aama(dir / "gerber-accumark10_aama_ORILEGWB.DXF");
  const DxfPattern astm = load_dxf_aama(dir / "gerber-accumark10_astm_ORILEGWB.DXF");
  ASSERT_EQ(aama.sizes.size(), astm.sizes.size());
  for (std::size_t s = 0; s < aama.sizes.size(); ++s) {
    expect_same_geometry(aama.sizes[s], astm.sizes[s], 0.01);  // 0.1 mm
  }
}

}  // namespace
}  // namespace toile
