// The pattern workspace under QTest on the offscreen platform (no GL): a
// piece drawn by clicking grid points, two pieces sewn by picking a span on
// each (the seam's lengths checked, a mismatch flagged, reversed with one
// click), pins, mirror and duplicate keeping seams on the same edges, save
// and reopen as .cloth and as pattern JSON; and a photo region made into a
// piece of its real size wearing the region's fabric.

#include <filesystem>
#include <fstream>

#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest/QtTest>

#include "studio/main_window.hpp"
#include "studio/pattern_canvas.hpp"
#include "studio/pattern_edits.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/photo_piece.hpp"
#include "test_util.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;
using namespace toile;
using namespace toile::studio;

class StudioPatternTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<test::TempDir> tmp_;
  std::unique_ptr<PatternWorkspace> ws_;

  PatternCanvas* canvas() { return ws_->canvas(); }
  void click_cm(double x, double y) {
    QTest::mouseClick(canvas(), Qt::LeftButton, {}, canvas()->to_view({x, y}).toPoint());
  }
  // A rectangle drawn on the grid by clicking its corners, closed on the first.
  void draw_rect(double x0, double y0, double x1, double y1) {
    ws_->set_tool(PatternTool::kDraw);
    click_cm(x0, y0);
    click_cm(x1, y0);
    click_cm(x1, y1);
    click_cm(x0, y1);
    click_cm(x0, y0);
  }
  // Picks the outline span between two outline points (cm) of one piece.
  void pick_span(Vec2 from, Vec2 to) {
    click_cm(from.x(), from.y());
    click_cm(to.x(), to.y());
  }

 private slots:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    tmp_ = std::make_unique<test::TempDir>();
    ws_ = std::make_unique<PatternWorkspace>();
    ws_->resize(1200, 800);
    ws_->show();
    QVERIFY(QTest::qWaitForWindowExposed(ws_.get()));
    ws_->set_grid_cm(2.0);
    // A board where 0..120 × 0..80 cm is in view.
    Garment g;
    g.name = "test";
    ws_->set_garment(g);
  }
  void cleanup() {
    ws_.reset();
    tmp_.reset();
  }

  void a_piece_is_drawn_by_clicking_grid_points() {
    // Clicks a little off the grid points snap to them.
    ws_->set_tool(PatternTool::kDraw);
    click_cm(10.3, 10.2);
    click_cm(49.8, 9.7);
    click_cm(50.2, 70.4);
    QCOMPARE(canvas()->draft().size(), 3u);
    click_cm(10, 70);
    click_cm(10, 10);  // the first point again: closes
    QCOMPARE(canvas()->draft().size(), 0u);
    QCOMPARE(ws_->garment().pieces.size(), 1u);
    const Piece& p = ws_->garment().pieces[0];
    QCOMPARE(p.outline.size(), 4u);
    QVERIFY(std::abs(outline_area(p.outline) - 40.0 * 60.0) < 1e-9);
    QCOMPARE(p.outline[0], Vec2(10, 10));
    QCOMPARE(p.name, std::string("piece_1"));
    // Enter closes too; a clockwise selection becomes counter-clockwise.
    click_cm(60, 10);
    click_cm(60, 30);
    click_cm(80, 30);
    QTest::keyClick(canvas(), Qt::Key_Return);
    QCOMPARE(ws_->garment().pieces.size(), 2u);
    QVERIFY(outline_area(ws_->garment().pieces[1].outline) > 0);
  }

  void two_pieces_are_sewn_and_the_seam_reversed() {
    draw_rect(10, 10, 40, 60);  // front
    draw_rect(60, 10, 90, 60);  // back
    ws_->set_tool(PatternTool::kSew);
    // The first piece's right side (bottom to top, outline order), then the
    // second's left side (top to bottom).
    pick_span({40, 10}, {40, 60});
    pick_span({60, 60}, {60, 10});
    QCOMPARE(ws_->garment().seams.size(), 1u);
    const Seam& s = ws_->garment().seams[0];
    QCOMPARE(s.a.piece, std::string("piece_1"));
    QCOMPARE(s.b.piece, std::string("piece_2"));
    const SeamCheck c = check_seam(ws_->garment(), s);
    QCOMPARE(c.length_a_cm, 50.0);
    QCOMPARE(c.length_b_cm, 50.0);
    QVERIFY(!s.same_direction);
    ws_->reverse_seam(0);
    QVERIFY(ws_->garment().seams[0].same_direction);
    // A side seam of a different length is flagged.
    pick_span({10, 60}, {10, 10});
    pick_span({60, 10}, {90, 10});
    QCOMPARE(ws_->garment().seams.size(), 2u);
    QVERIFY(check_seam(ws_->garment(), ws_->garment().seams[1]).mismatch_cm() > kSeamMismatchCm);

    // Pins go on the piece under the click, bound to the landmark.
    ws_->set_tool(PatternTool::kPin);
    canvas()->set_pin_landmark("shoulder_left");
    click_cm(20, 58);
    QCOMPARE(ws_->garment().constraints.size(), 1u);
    QCOMPARE(ws_->garment().constraints[0].landmark, std::string("shoulder_left"));
    QCOMPARE(ws_->garment().constraints[0].piece, std::string("piece_1"));
  }

  void mirror_and_duplicate_keep_the_seams_on_their_edges() {
    draw_rect(10, 10, 40, 60);
    draw_rect(60, 10, 90, 60);
    ws_->set_tool(PatternTool::kSew);
    pick_span({40, 10}, {40, 60});
    pick_span({60, 60}, {60, 10});
    Garment g = ws_->garment();
    const std::vector<Vec2> before = span_points(g.pieces[0], g.seams[0].a.span);
    mirror_piece(g, 0);
    // The same stretch of outline, mirrored, now runs the other way.
    const std::vector<Vec2> after = span_points(g.pieces[0], g.seams[0].a.span);
    QCOMPARE(after.size(), before.size());
    for (std::size_t i = 0; i < after.size(); ++i)
      QCOMPARE(after[i],
               Vec2(50 - before[before.size() - 1 - i].x(), before[before.size() - 1 - i].y()));
    QVERIFY(g.seams[0].same_direction);
    QVERIFY(outline_area(g.pieces[0].outline) > 0);
    const int copy = duplicate_piece(g, 1);
    QCOMPARE(g.pieces[static_cast<std::size_t>(copy)].name, std::string("piece_2_copy"));
    QCOMPARE(g.seams.size(), 1u);
    // Dragging a piece moves it by whole grid cells.
    ws_->set_tool(PatternTool::kSelect);
    const QPoint from = canvas()->to_view({25, 30}).toPoint();
    const QPoint to = canvas()->to_view({31, 34}).toPoint();
    QTest::mousePress(canvas(), Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(to), canvas()->mapToGlobal(QPointF(to)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas(), &move);
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, to);
    QCOMPARE(ws_->garment().pieces[0].outline[0], Vec2(16, 14));
  }

  void save_and_reopen_cloth_and_json() {
    draw_rect(10, 10, 40, 60);
    draw_rect(60, 10, 90, 60);
    ws_->set_tool(PatternTool::kSew);
    pick_span({40, 10}, {40, 60});
    pick_span({60, 60}, {60, 10});
    const Garment drawn = ws_->garment();

    const fs::path json = tmp_->path() / "two.json";
    QVERIFY(ws_->save_file(json));
    ws_->set_garment(Garment{});
    QVERIFY(ws_->open_file(json));
    QVERIFY(ws_->garment() == drawn);  // JSON keeps the outlines exactly

    const fs::path cloth = tmp_->path() / "two.cloth";
    QSignalSpy save_errors(ws_.get(), &PatternWorkspace::error);
    QVERIFY2(ws_->save_file(cloth),
             save_errors.isEmpty() ? "" : qPrintable(save_errors.at(0).at(1).toString()));
    ws_->set_garment(Garment{});
    QVERIFY(ws_->open_file(cloth));
    // .cloth stores grid nodes: the outlines come back as the boundary of
    // each piece's nodes, the same rectangles with a vertex per node.
    const Garment& back = ws_->garment();
    QCOMPARE(back.pieces.size(), 2u);
    QCOMPARE(back.seams.size(), 1u);
    for (std::size_t i = 0; i < 2; ++i) {
      QVERIFY(std::abs(outline_area(back.pieces[i].outline) - 30.0 * 50.0) < 1.0);
      QCOMPARE(back.pieces[i].name, drawn.pieces[i].name);
    }
    const SeamCheck c = check_seam(back, back.seams[0]);
    QVERIFY(std::abs(c.length_a_cm - 50.0) < 1e-6);
    QVERIFY(std::abs(c.length_b_cm - 50.0) < 1e-6);

    // A file that is not a pattern: an error, the garment kept.
    const fs::path bad = tmp_->path() / "bad.cloth";
    std::ofstream(bad) << "not a cloth file\n";
    QSignalSpy errors(ws_.get(), &PatternWorkspace::error);
    QVERIFY(!ws_->open_file(bad));
    QCOMPARE(errors.size(), 1);
    QCOMPARE(ws_->garment().pieces.size(), 2u);
  }

  void a_photo_region_becomes_a_piece_of_its_real_size() {
    // A 300 × 450 px rectangle (y down) with a little noise of a drawn
    // outline, at 10 px per cm: 30 × 45 cm.
    Polygon outline;
    for (int i = 0; i <= 30; ++i) outline.push_back({100.0f + 10 * i, 200.0f + (i % 2) * 0.8f});
    for (int i = 1; i <= 45; ++i) outline.push_back({400.0f, 200.0f + 10 * i});
    for (int i = 1; i <= 30; ++i) outline.push_back({400.0f - 10 * i, 650.0f});
    for (int i = 1; i < 45; ++i) outline.push_back({100.0f, 650.0f - 10 * i});
    const Piece p = piece_from_region(outline, 10.0, "bodice");
    QCOMPARE(p.name, std::string("bodice"));
    QVERIFY2(p.outline.size() <= 6, qPrintable(QString::number(p.outline.size())));
    Eigen::AlignedBox2d box;
    for (const Vec2& v : p.outline) box.extend(v);
    QVERIFY(std::abs(box.sizes().x() - 30.0) < 0.2);
    QVERIFY(std::abs(box.sizes().y() - 45.0) < 0.2);
    QVERIFY(box.min().isZero(1e-9));
    QVERIFY(outline_area(p.outline) > 0);  // counter-clockwise after the flip
    QVERIFY(std::abs(outline_area(p.outline) - 30.0 * 45.0) < 30.0);

    // In the workspace the piece keeps its fabric, and Drape hands both on.
    const GarmentTexture plaid{cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 0, 200)), 20.0, 20.0};
    ws_->add_piece(p, plaid);
    QVERIFY(ws_->texture_of("bodice").has_value());
    QSignalSpy drape(ws_.get(), &PatternWorkspace::drape_requested);
    for (QPushButton* b : ws_->findChildren<QPushButton*>())
      if (b->text() == "Drape") b->click();
    QCOMPARE(drape.size(), 1);
    QCOMPARE(drape.at(0).at(0).value<Garment>().pieces.size(), 1u);
    const auto sent = drape.at(0).at(1).value<std::optional<GarmentTexture>>();
    QVERIFY(sent.has_value());
    QCOMPARE(sent->width_cm, 20.0);
  }

  void the_selected_region_of_the_document_becomes_a_piece_with_its_fabric() {
    StudioOptions o;
    o.library_dir = tmp_->path() / "library";
    o.recovery_dir = tmp_->path() / "recovery";
    o.offer_recovery = false;
    o.modal_errors = false;
    MainWindow window(o);
    SampleScene scene = make_sample_scene();
    const fs::path dir = tmp_->path() / "doc";
    fs::create_directories(dir);
    save_image(dir / "model.png", scene.photo);
    scene.document.photo_href = "model.png";
    save_mapping_document(scene.document, dir / "document.xml");
    QSignalSpy loaded(&window, &MainWindow::loaded);
    window.open_document(dir / "document.xml");
    QVERIFY(loaded.wait(30000));
    QVERIFY(!window.document().doc().regions.empty());
    window.document().select(0);
    const RegionSpec& r = window.document().doc().regions[0];
    const cv::Rect2f bounds = polygon_bounds(r.shape.outline);
    QVERIFY(window.piece_from_selected_region(r.placement.px_per_cm));
    QCOMPARE(window.workspace(), Workspace::kPattern);
    const Garment& g = window.pattern()->garment();
    QCOMPARE(g.pieces.size(), 1u);
    Eigen::AlignedBox2d box;
    for (const Vec2& v : g.pieces[0].outline) box.extend(v);
    const double tolerance = 1.0;  // cm: approxPolyDP's 0.5 cm either side
    QVERIFY(std::abs(box.sizes().x() - bounds.width / r.placement.px_per_cm) < tolerance);
    QVERIFY(std::abs(box.sizes().y() - bounds.height / r.placement.px_per_cm) < tolerance);
    const std::optional<GarmentTexture> t = window.pattern()->texture_of(g.pieces[0].name);
    QVERIFY(t.has_value());
    QVERIFY(!t->bgr.empty());
    QVERIFY(t->width_cm > 0 && t->height_cm > 0);
    QVERIFY(!window.piece_from_selected_region(0.0));  // a bad scale: an error, no piece
    QCOMPARE(window.pattern()->garment().pieces.size(), 1u);
  }
};

QTEST_MAIN(StudioPatternTest)
#include "studio_pattern_test.moc"
