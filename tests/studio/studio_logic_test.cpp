// The studio's GUI-free logic: document edits, mesh drags with falloff and
// fold-over refusal, the preview renderer, GrabCut snapping, the recovery
// store, the fabric window's source-plane image and the pattern board's
// layout.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "studio/document_edits.hpp"
#include "studio/fabric_window.hpp"
#include "studio/mesh_edit.hpp"
#include "studio/pattern_edits.hpp"
#include "studio/piece_fabrics.hpp"
#include "studio/preview.hpp"
#include "studio/recovery.hpp"
#include "studio/snap_region.hpp"
#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

Polygon square(float x, float y, float side) {
  return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
}

TEST(DocumentEdits, NewRegionHasAnUndeformedMeshOverItsFeatheredBounds) {
  const RegionSpec r = make_region(square(100, 200, 50), "r", cv::Size(400, 1000), "", {1, 2, 3});
  EXPECT_EQ(r.color, cv::Vec3b(1, 2, 3));
  EXPECT_TRUE(r.fabric_id.empty());
  EXPECT_DOUBLE_EQ(r.placement.px_per_cm, 5.0);  // 1000 px / 200 cm
  EXPECT_EQ(r.source_mesh.rows, kDefaultMeshRows);
  EXPECT_EQ(r.source_mesh, r.dest_mesh);
  // 3 × 0.8 + 1 = 3.4 px of margin on every side.
  EXPECT_FLOAT_EQ(r.source_mesh.at(0, 0).x, 96.6f);
  EXPECT_FLOAT_EQ(r.source_mesh.at(0, 0).y, 196.6f);
  EXPECT_FLOAT_EQ(r.source_mesh.at(r.source_mesh.rows - 1, r.source_mesh.cols - 1).x, 153.4f);
  MappingDocument doc;
  doc.photo_href = "p.png";
  doc.regions = {r};
  EXPECT_NO_THROW(validate_mapping_document(doc, "doc"));
}

TEST(DocumentEdits, RegionNamesAndFabricIdsAreUnique) {
  MappingDocument doc;
  doc.regions.resize(2);
  doc.regions[0].name = "region 3";
  doc.regions[1].name = "region 4";
  EXPECT_EQ(unused_region_name(doc), "region 5");
  FabricRef plaid{"plaid", "", "plaid", {}, {}};
  EXPECT_EQ(add_fabric(doc, plaid), "plaid");
  EXPECT_EQ(add_fabric(doc, plaid), "plaid");  // the same fabric is reused
  FabricRef other{"plaid", "", "plaid:period=4", {}, {}};
  EXPECT_EQ(add_fabric(doc, other), "plaid-2");
  EXPECT_EQ(doc.fabrics.size(), 2u);
}

TEST(DocumentEdits, OutlineEditsRefitOnlyAnUndeformedMesh) {
  RegionSpec r = make_region(square(0, 0, 100), "r", cv::Size(500, 500), "f", {});
  set_outline(r, square(0, 0, 200));
  EXPECT_FLOAT_EQ(mesh_bounds(r.dest_mesh).width, 200 + 2 * 3.4f);
  r.dest_mesh.at(1, 1).x += 5;
  const ControlMesh bent = r.dest_mesh;
  set_outline(r, square(0, 0, 300));
  EXPECT_EQ(r.dest_mesh, bent);
}

TEST(DocumentEdits, HrefsRebaseBetweenFolders) {
  MappingDocument doc;
  doc.photo_href = "photos/model.png";
  doc.fabrics = {{"a", "../fabrics/denim.png", "", {}, {}}, {"b", "", "plaid", {}, {}}};
  rebase_hrefs(doc, "/data/looks", {});
  EXPECT_EQ(doc.photo_href, "/data/looks/photos/model.png");
  EXPECT_EQ(doc.fabrics[0].href, "/data/fabrics/denim.png");
  EXPECT_EQ(doc.fabrics[1].href, "");
  rebase_hrefs(doc, {}, "/data/other");
  EXPECT_EQ(doc.photo_href, "../looks/photos/model.png");
  EXPECT_EQ(doc.fabrics[0].href, "../fabrics/denim.png");
}

TEST(DocumentEdits, RegionAtPicksTheTopmostOutsideHoles) {
  MappingDocument doc;
  doc.regions.resize(2);
  doc.regions[0].shape.outline = square(0, 0, 100);
  doc.regions[1].shape.outline = square(50, 50, 100);
  doc.regions[1].shape.holes = {square(60, 60, 10)};
  EXPECT_EQ(region_at(doc, {10, 10}), 0);
  EXPECT_EQ(region_at(doc, {75, 75}), 1);
  EXPECT_EQ(region_at(doc, {65, 65}), 0);  // in region 1's hole, so region 0 shows
  EXPECT_EQ(region_at(doc, {200, 10}), -1);
}

TEST(MeshEdit, FalloffWeightIsSmoothAndBounded) {
  EXPECT_FLOAT_EQ(falloff_weight(0, 10), 1.0f);
  EXPECT_FLOAT_EQ(falloff_weight(5, 10), 0.5625f);  // (1 − 0.25)²
  EXPECT_FLOAT_EQ(falloff_weight(10, 10), 0.0f);
  EXPECT_FLOAT_EQ(falloff_weight(3, 0), 0.0f);
}

TEST(MeshEdit, DragMovesTheSelectionAndNeighboursByFalloff) {
  const ControlMesh start = make_control_mesh(cv::Rect2f(0, 0, 400, 400), 5, 5);  // 100 px apart
  const cv::Point2f delta(10, -6);
  const MeshDrag single = drag_mesh_points(start, {12}, delta, 0, false);
  EXPECT_FALSE(single.refused);
  for (std::size_t i = 0; i < start.points.size(); ++i) {
    EXPECT_EQ(single.mesh.points[i], start.points[i] + (i == 12 ? delta : cv::Point2f()));
  }
  const MeshDrag soft = drag_mesh_points(start, {12}, delta, 200, false);
  // A neighbour 100 px away moves by (1 − 0.25)² of the drag; 200 px away not at all.
  EXPECT_NEAR(soft.mesh.at(2, 3).x - start.at(2, 3).x, 10 * 0.5625f, 1e-4);
  EXPECT_EQ(soft.mesh.at(2, 4), start.at(2, 4));
  const MeshDrag pair = drag_mesh_points(start, {6, 8}, delta, 0, false);
  EXPECT_EQ(pair.mesh.at(1, 1), start.at(1, 1) + delta);
  EXPECT_EQ(pair.mesh.at(1, 3), start.at(1, 3) + delta);
  EXPECT_EQ(pair.mesh.at(1, 2), start.at(1, 2));
}

TEST(MeshEdit, FoldOverIsRefusedAndThePointStopsShort) {
  const ControlMesh start = make_control_mesh(cv::Rect2f(0, 0, 400, 400), 5, 5);
  // Point (2, 2) dragged 150 px right would pass (2, 3), 100 px to its right.
  const MeshDrag drag = drag_mesh_points(start, {12}, {150, 0}, 0, false);
  EXPECT_TRUE(drag.refused);
  EXPECT_NE(drag.reason.find("row"), std::string::npos) << drag.reason;
  EXPECT_FALSE(find_fold_over(drag.mesh, false));
  // It stops within a 1/1024 of the drag before its neighbour.
  EXPECT_LT(drag.mesh.at(2, 2).x, start.at(2, 3).x);
  EXPECT_GT(drag.mesh.at(2, 2).x, start.at(2, 3).x - 150.0f / 1024 - 1e-3f);
  // The inverse bilinear warp also refuses a cell turned concave.
  const MeshDrag concave = drag_mesh_points(start, {12}, {60, 60}, 0, true);
  EXPECT_FALSE(find_fold_over(concave.mesh, true));
}

TEST(MeshEdit, PickingPoints) {
  const ControlMesh m = make_control_mesh(cv::Rect2f(0, 0, 100, 100), 3, 3);
  EXPECT_EQ(nearest_point(m, {52, 49}, 5), 4);
  EXPECT_EQ(nearest_point(m, {25, 25}, 5), -1);
  EXPECT_EQ(points_in_rect(m, cv::Rect2f(-1, -1, 60, 60)), (std::vector<int>{0, 1, 3, 4}));
}

TEST(Preview, ScaleKeepsTheScreenSizedPhotoBelowTheBudget) {
  EXPECT_DOUBLE_EQ(preview_scale({1000, 800}), 1.0);
  const double s = preview_scale({4000, 3000});
  EXPECT_NEAR(4000 * s * 3000 * s, kPreviewPixels, 1.0);
}

TEST(Preview, ScaleFollowsTheViewInPowersOfTwo) {
  const cv::Size big(4000, 3000);
  EXPECT_DOUBLE_EQ(preview_scale_for_view(big, 0.2), 0.25);  // fitted: a quarter
  EXPECT_DOUBLE_EQ(preview_scale_for_view(big, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(preview_scale_for_view(big, 0.1), 0.125);
  EXPECT_DOUBLE_EQ(preview_scale_for_view(big, 2.0), preview_scale(big));  // capped
  EXPECT_DOUBLE_EQ(preview_scale_for_view({800, 600}, 3.0), 1.0);
}

TEST(Preview, ScaledRegionCoversTheSameFabric) {
  const SampleScene scene = make_sample_scene("plaid");
  const RegionSpec& r = scene.document.regions.front();
  const RegionSpec half = scale_region(r, 0.5);
  EXPECT_FLOAT_EQ(half.shape.outline[3].x, r.shape.outline[3].x * 0.5f);
  EXPECT_FLOAT_EQ(half.dest_mesh.points[10].y, r.dest_mesh.points[10].y * 0.5f);
  EXPECT_FLOAT_EQ(half.feather_px, r.feather_px * 0.5f);
  EXPECT_DOUBLE_EQ(half.placement.px_per_cm, r.placement.px_per_cm * 0.5);
  EXPECT_EQ(half.placement.offset_cm, r.placement.offset_cm);  // centimetres of fabric
}

TEST(Preview, PreviewRenderMatchesTheFullRenderDownscaled) {
  const SampleScene scene = make_sample_scene("plaid");
  const FabricSet fabrics = load_fabrics(scene.document, {});
  Mapper full(scene.photo);
  cv::Mat expected;
  cv::resize(full.render(scene.document.regions, fabrics), expected, cv::Size(384, 512), 0, 0,
             cv::INTER_AREA);
  PreviewRenderer preview(scene.photo, 0.5);
  const cv::Mat got = preview.render(scene.document.regions, fabrics);
  ASSERT_EQ(got.size(), expected.size());
  cv::Mat diff;
  cv::absdiff(got, expected, diff);
  // The same mapping at half resolution: the plaid's lines agree to a few
  // levels on average (mip filtering differs from area averaging only at edges).
  EXPECT_LT(cv::mean(diff)[0], 4.0);
  // And it is the mapping, not the bare photo.
  cv::Mat photo_small;
  cv::resize(scene.photo, photo_small, got.size(), 0, 0, cv::INTER_AREA);
  cv::absdiff(got, photo_small, diff);
  EXPECT_GT(cv::mean(diff)[0], 10.0);
}

// The dress's own outline rasterised, for comparing snapped outlines with.
cv::Mat mask_of(const Polygon& outline, cv::Size size) {
  return rasterize_region({outline, {}}, cv::Rect(0, 0, size.width, size.height), 0) > 127;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / cv::countNonZero(a | b);
}

TEST(SnapRegion, RectangleAroundTheDressSnapsToIt) {
  const SampleScene scene = make_sample_scene("plaid");
  const Polygon truth = scene.document.regions.front().shape.outline;
  const cv::Rect2f box = polygon_bounds(truth);
  const cv::Rect2f loose(box.x - 30, box.y - 20, box.width + 60, box.height + 40);
  const Polygon snapped = snap_rect_to_garment(scene.photo, loose);
  ASSERT_GE(snapped.size(), 3u);
  const double overlap =
      iou(mask_of(snapped, scene.photo.size()), mask_of(truth, scene.photo.size()));
  // The rectangle alone covers the dress by much less.
  const double rect_overlap =
      iou(mask_of({loose.tl(), {loose.br().x, loose.y}, loose.br(), {loose.x, loose.br().y}},
                  scene.photo.size()),
          mask_of(truth, scene.photo.size()));
  EXPECT_GT(overlap, 0.85) << "rectangle alone: " << rect_overlap;
  EXPECT_LT(rect_overlap, 0.7);
}

TEST(SnapRegion, RoughOutlineSnapsToTheDress) {
  const SampleScene scene = make_sample_scene("plaid");
  const Polygon truth = scene.document.regions.front().shape.outline;
  const cv::Rect2f b = polygon_bounds(truth);
  // A rough trapezoid a designer might click in four points.
  const Polygon rough{{b.x + 80, b.y - 10},
                      {b.br().x - 80, b.y - 10},
                      {b.br().x + 15, b.br().y + 10},
                      {b.x - 15, b.br().y + 10}};
  const Polygon snapped = snap_outline_to_garment(scene.photo, rough);
  ASSERT_GE(snapped.size(), 3u);
  const cv::Mat t = mask_of(truth, scene.photo.size());
  EXPECT_GT(iou(mask_of(snapped, scene.photo.size()), t), 0.85);
  EXPECT_GT(iou(mask_of(snapped, scene.photo.size()), t),
            iou(mask_of(rough, scene.photo.size()), t));
}

TEST(Recovery, WrittenFilesAreFoundOnlyWhenTheirProcessIsGone) {
  test::TempDir dir;
  const SampleScene scene = make_sample_scene("plaid");
  MappingDocument doc = scene.document;
  doc.photo_href = "/abs/photo.png";
  // No process has a pid this large (pid_max is at most 2^22).
  RecoveryStore crashed(dir.path(), 99999999);
  crashed.write(doc, "/abs/look.xml");
  RecoveryStore me(dir.path(), 12345678);
  const std::vector<RecoveredDocument> found = me.left_by_crashes();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].doc, doc);
  EXPECT_EQ(found[0].original, fs::path("/abs/look.xml"));
  EXPECT_TRUE(found[0].saved.isValid());
  // A running process's own file is not offered: this test process's.
  RecoveryStore running(dir.path(), static_cast<long long>(::getpid()));
  running.write(doc, {});
  EXPECT_EQ(me.left_by_crashes().size(), 1u);
  running.clear();
  RecoveryStore::discard(found[0]);
  EXPECT_TRUE(me.left_by_crashes().empty());
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(FabricWindow, SourcePlaneShowsTheFabricThroughThePlacement) {
  // Stripes 2 cm wide per colour pair (14325a / f0ebeb), 10 px per cm: one
  // stripe per 10 photo pixels along x, none along y.
  RegionSpec r = make_region(square(0, 0, 100), "r", cv::Size(100, 2000), "f", {});
  r.placement.px_per_cm = 10;
  const FabricImage stripes = make_procedural_fabric("stripes");
  const cv::Mat img = source_plane_image(r, &stripes, 1.0);
  EXPECT_EQ(img.size(), cv::Size(107, 107));  // the mesh's bounds: 100 + 2 × 3.4
  // The stripes' weave varies a texel by a few levels; the stripes by ~150.
  const auto dist = [&](int y0, int x0, int y1, int x1) {
    return cv::norm(cv::Vec3d(img.at<cv::Vec3b>(y0, x0)) - cv::Vec3d(img.at<cv::Vec3b>(y1, x1)));
  };
  EXPECT_LT(dist(2, 3, 90, 3), 12);     // constant down a column
  EXPECT_GT(dist(50, 3, 50, 13), 150);  // alternating across
  EXPECT_LT(dist(50, 3, 50, 23), 12);   // period 20 px
  r.color = cv::Vec3b(10, 20, 30);
  EXPECT_EQ(source_plane_image(r, &stripes, 1.0).at<cv::Vec3b>(5, 5), cv::Vec3b(10, 20, 30));
}

Eigen::AlignedBox2d board_box(const Piece& piece) {
  Eigen::AlignedBox2d box;
  for (const Vec2& v : piece.outline) box.extend(v);
  return box;
}

// The seam list says how a seam's sides meet: matched, eased, gathered, or
// beyond any gather (the only case drawn red: the drape refuses it).
TEST(SeamFit, SaysEasedGatheredOrRefused) {
  EXPECT_EQ(seam_fit({50.0, 50.4}), "");
  EXPECT_EQ(seam_fit({90.0, 91.5}), "eased 1.5 cm");
  EXPECT_EQ(seam_fit({28.7, 22.0}), "gathered 1.30:1");
  EXPECT_FALSE((SeamCheck{28.7, 22.0}.beyond_gather()));
  EXPECT_EQ(seam_fit({60.0, 3.0}), "\u26a0 20.0:1, more than any gather (4:1)");
  EXPECT_TRUE((SeamCheck{60.0, 3.0}.beyond_gather()));
}

// GarmentCode's jumpsuit, its twelve panels each drawn round its own
// origin, laid out: no two pieces overlap; the front row above the back
// row above the sleeves; each row in the order its pieces lie round the
// body; and every outline point still goes to the same place in 3D.
TEST(PatternLayout, PutsImportedPiecesSideBySideInRowsKeepingTheir3DPlacement) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent";
  Garment g =
      load_garmentcode(test::shared_data() / "patterns/garmentcode/js_mean_all_specification.json")
          .garments.front();
  std::vector<std::vector<Vec3>> placed;
  for (const Piece& p : g.pieces) {
    placed.emplace_back();
    for (const Vec2& v : p.outline) placed.back().push_back(*own_position_cm(p, v));
  }
  lay_out_pieces(g);
  for (std::size_t i = 0; i < g.pieces.size(); ++i) {
    for (std::size_t k = 0; k < g.pieces[i].outline.size(); ++k)
      EXPECT_NEAR((*own_position_cm(g.pieces[i], g.pieces[i].outline[k]) - placed[i][k]).norm(),
                  0.0, 1e-9);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_FALSE(board_box(g.pieces[i]).intersects(board_box(g.pieces[j])))
          << g.pieces[i].name << " on " << g.pieces[j].name;
  }
  std::map<PatternRow, Eigen::AlignedBox2d> rows;
  for (const Piece& p : g.pieces) rows[pattern_row(g, p)].extend(board_box(p));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_GT(rows[PatternRow::kFront].min().y(), rows[PatternRow::kBack].max().y());
  EXPECT_GT(rows[PatternRow::kBack].min().y(), rows[PatternRow::kOthers].max().y());
  EXPECT_EQ(pattern_row(g, *g.find_piece("left_sleeve_f")), PatternRow::kOthers);
  // The front row from the body's right: right_ftorso left of left_ftorso.
  EXPECT_LT(board_box(*g.find_piece("right_ftorso")).max().x(),
            board_box(*g.find_piece("left_ftorso")).min().x());
  // Laid out, the board has no overlap: laying out again keeps it.
  const Garment laid = g;
  lay_out_pieces(g);
  EXPECT_EQ(g, laid);
}

// The samples are drafted on one spot: laid out, they no longer overlap,
// and their pins move with their pieces.
TEST(PatternLayout, SeparatesTheSamplesPiecesAndMovesTheirPins) {
  Garment g = make_sample_garment("tshirt");
  const Vec2 pin = g.constraints.front().point_cm;
  const Vec2 corner = g.find_piece(g.constraints.front().piece)->outline.front();
  lay_out_pieces(g);
  for (std::size_t i = 0; i < g.pieces.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_FALSE(board_box(g.pieces[i]).intersects(board_box(g.pieces[j])));
  const Vec2 moved = g.find_piece(g.constraints.front().piece)->outline.front() - corner;
  EXPECT_NEAR((g.constraints.front().point_cm - (pin + moved)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace toile::studio

namespace toile::studio {

// ---- a fabric per piece (piece_fabrics.hpp) -----------------------------------

TEST(PieceFabrics, SplitByPieceGivesEachTriangleToItsPiece) {
  // Two quads side by side sharing the middle edge, as a seam welds two
  // pieces: the shared vertices carry the lower piece (0).
  render::SceneMesh whole;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 2; ++y)
      whole.positions.insert(whole.positions.end(), {1.0f * x, 1.0f * y, 0});
  whole.normals.assign(whole.positions.size(), 0.0f);
  for (std::size_t i = 2; i < whole.normals.size(); i += 3) whole.normals[i] = 1.0f;
  // Vertex 2x + y; piece 0 on x 0..1, piece 1 on x 1..2.
  whole.indices = {0, 2, 3, 0, 3, 1, 2, 4, 5, 2, 5, 3};
  const std::vector<int> piece_of_vertex{0, 0, 0, 0, 1, 1};
  std::vector<Eigen::Vector2d> uv_of_vertex;
  for (int v = 0; v < 6; ++v) uv_of_vertex.emplace_back(0.1 * v, 0.0);
  std::vector<std::vector<Eigen::Vector2d>> uvs;
  const std::vector<render::SceneMesh> parts =
      split_by_piece(whole, piece_of_vertex, 2, uv_of_vertex, &uvs);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].indices.size(), 6u);
  EXPECT_EQ(parts[1].indices.size(), 6u);  // the triangles on the seam edge go to piece 1
  EXPECT_EQ(parts[0].positions.size(), 12u);
  EXPECT_EQ(parts[1].positions.size(), 12u);
  EXPECT_EQ(uvs[1].size(), 4u);
  EXPECT_NO_THROW(render::validate_scene(render::Scene{{parts[0], parts[1]}}));
  EXPECT_THROW(split_by_piece(whole, {0, 1}, 2, {}, nullptr), InputError);
}

TEST(PieceFabrics, SwatchesDominantFabricAndTheSideFile) {
  for (const FabricProperties& f : fabric_presets()) {
    const GarmentTexture t = preset_swatch(f.name);
    EXPECT_EQ(t.bgr.type(), CV_8UC3);
    EXPECT_GT(t.width_cm, 0.0);
  }
  // Denim is indigo: blue over red.
  const cv::Scalar denim = cv::mean(preset_swatch("denim").bgr);
  EXPECT_GT(denim[0], 1.5 * denim[2]);
  EXPECT_THROW(preset_swatch("tweed"), InputError);

  Garment g;
  Piece small, large;
  small.name = "small";
  small.outline = {{0, 0}, {10, 0}, {10, 10}};
  large.name = "large";
  large.outline = {{0, 0}, {50, 0}, {50, 50}, {0, 50}};
  large.side = PieceSide::kBack;
  g.pieces = {small, large};
  EXPECT_TRUE(piece_physics(g, {}).empty());
  // Only the pieces of the garment, each with its preset's physics.
  const auto physics = piece_physics(g, {{"large", "denim"}, {"gone", "silk_charmeuse"}});
  ASSERT_EQ(physics.size(), 1u);
  EXPECT_EQ(physics.at("large").name, "denim");
  EXPECT_EQ(physics.at("large").areal_density, fabric_preset("denim").areal_density);
  EXPECT_THROW(piece_physics(g, {{"small", "tweed"}}), InputError);
  EXPECT_EQ(fabric_of({{"large", "denim"}}, "small", "silk_charmeuse"), "silk_charmeuse");

  test::TempDir tmp;
  const fs::path side = piece_fabrics_file(tmp.path() / "dress.cloth");
  EXPECT_EQ(side.filename(), "dress.cloth.fabrics.json");
  const PieceFabrics fabrics{{"front", "denim"}, {"back", "silk_charmeuse"}};
  save_piece_fabrics(side, fabrics);
  EXPECT_EQ(load_piece_fabrics(side), fabrics);
  std::ofstream(side) << R"({"format": "toile-studio-piece-fabrics", "version": 1,
                            "pieces": {"front": "tweed"}})";
  try {
    load_piece_fabrics(side);
    FAIL() << "a fabric that is not a preset";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("front"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(side.string()), std::string::npos) << e.what();
  }
  std::ofstream(side) << "{ not json";
  EXPECT_THROW(load_piece_fabrics(side), InputError);
}

}  // namespace toile::studio
