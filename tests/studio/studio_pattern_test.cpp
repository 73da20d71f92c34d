// The pattern workspace under QTest on the offscreen platform (no GL): a
// piece drawn by clicking grid points, two pieces sewn by picking a span on
// each (the seam's lengths checked, a mismatch flagged, reversed with one
// click), pins, mirror and duplicate keeping seams on the same edges, save
// and reopen as .cloth and as pattern JSON; and a photo region made into a
// piece of its real size wearing the region's fabric; undo and redo of the
// edits restore the pattern exactly.

#include <filesystem>
#include <fstream>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QInputDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest/QtTest>

#include "studio/main_window.hpp"
#include "studio/pattern_canvas.hpp"
#include "studio/pattern_edits.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/photo_piece.hpp"
#include "studio/work_view.hpp"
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
  // Two 30 × 50 cm pieces drawn side by side and sewn along their facing sides.
  Garment draw_two_sewn_rectangles() {
    draw_rect(10, 10, 40, 60);
    draw_rect(60, 10, 90, 60);
    ws_->set_tool(PatternTool::kSew);
    pick_span({40, 10}, {40, 60});
    pick_span({60, 60}, {60, 10});
    return ws_->garment();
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
  // Presses at `from` (cm), moves to `to` and releases there.
  void drag_cm(Vec2 from_cm, Vec2 to_cm) {
    const QPoint from = canvas()->to_view(from_cm).toPoint();
    const QPoint to = canvas()->to_view(to_cm).toPoint();
    QTest::mousePress(canvas(), Qt::LeftButton, {}, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(to), canvas()->mapToGlobal(QPointF(to)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas(), &move);
    QTest::mouseRelease(canvas(), Qt::LeftButton, {}, to);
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
    // The marks a pattern maker's file carries go with the piece.
    Piece& marked = g.pieces[0];
    marked.cut_outline = {{9, 9}, {41, 9}, {41, 61}, {9, 61}};
    marked.notches = {{{10, 30}, 180, NotchKind::kSlit, 0, 0}};
    marked.drill_holes = {{20, 20}};
    mirror_piece(g, 0);
    QCOMPARE(g.pieces[0].notches[0].at_cm, Vec2(40, 30));
    QCOMPARE(g.pieces[0].notches[0].angle_deg, 0.0);
    QCOMPARE(g.pieces[0].drill_holes[0], Vec2(30, 20));
    QVERIFY(outline_area(g.pieces[0].cut_outline) > 0);
    move_piece(g, 0, {5, -2});
    QCOMPARE(g.pieces[0].drill_holes[0], Vec2(35, 18));
    QCOMPARE(g.pieces[0].cut_outline[0].y(), 59.0);
    mirror_piece(g, 0);  // back as it was, moved
    const int copy = duplicate_piece(g, 1);
    QCOMPARE(g.pieces[static_cast<std::size_t>(copy)].name, std::string("piece_2_copy"));
    QCOMPARE(g.seams.size(), 1u);
    // Dragging a piece moves it by whole grid cells.
    ws_->set_tool(PatternTool::kSelect);
    drag_cm({25, 30}, {31, 34});
    QCOMPARE(ws_->garment().pieces[0].outline[0], Vec2(16, 14));
  }

  void free_points_and_curves() {
    // With Shift, points go where clicked, off the 2 cm grid.
    ws_->set_tool(PatternTool::kDraw);
    const std::vector<Vec2> free{{10.5, 10.3}, {41.1, 10.3}, {41.1, 60.7}, {10.5, 60.7}};
    for (const Vec2& v : free)
      QTest::mouseClick(canvas(), Qt::LeftButton, Qt::ShiftModifier,
                        canvas()->to_view(v).toPoint());
    QTest::keyClick(canvas(), Qt::Key_Return);
    QCOMPARE(ws_->garment().pieces.size(), 1u);
    const Piece& p = ws_->garment().pieces[0];
    QCOMPARE(p.outline.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)  // as clicked, to the view's pixel (1/scale cm)
      QVERIFY2((p.outline[i] - free[i]).norm() < 0.3,
               qPrintable(QString("%1, %2").arg(p.outline[i].x()).arg(p.outline[i].y())));
    QVERIFY(std::abs(p.outline[0].x() / 2.0 - std::round(p.outline[0].x() / 2.0)) > 0.05);

    // A rectangle on the grid, its bottom bent 6 cm down by dragging the
    // middle of it: a parabola through (25, 4), flattened to 0.05 cm, its
    // area 2/3 · 30 · 6 cm² more; the right side's seam keeps its stretch.
    draw_rect(50, 10, 80, 60);
    draw_rect(90, 10, 120, 60);
    ws_->set_tool(PatternTool::kSew);
    pick_span({80, 10}, {80, 60});
    pick_span({90, 60}, {90, 10});
    QCOMPARE(ws_->garment().seams.size(), 1u);
    const Garment before = ws_->garment();
    const double seam_before = check_seam(before, before.seams[0]).length_a_cm;
    ws_->set_tool(PatternTool::kCurve);
    drag_cm({65, 10}, {65, 4});
    const Piece& bent = ws_->garment().pieces[1];
    QVERIFY2(bent.outline.size() > 8, qPrintable(QString::number(bent.outline.size())));
    double lowest = 1e9;
    for (const Vec2& v : bent.outline) lowest = std::min(lowest, v.y());
    QVERIFY2(std::abs(lowest - 4.0) < 0.3, qPrintable(QString::number(lowest)));
    const double area = outline_area(bent.outline);
    QVERIFY2(std::abs(area - (30.0 * 50.0 + 2.0 / 3.0 * 30.0 * 6.0)) < 2.0,
             qPrintable(QString::number(area)));
    // Every new point on the curve: within the flattening tolerance of it.
    // (where the release landed: the view's whole pixel nearest (65, 4))
    const Vec2 through = canvas()->to_cm(QPointF(canvas()->to_view({65, 4}).toPoint()));
    const Vec2 a(50, 10), b(80, 10), c = quadratic_control(a, b, through);
    for (const Vec2& v : bent.outline) {
      if (v.y() >= 10.0 - 1e-9) continue;
      double nearest = 1e9;
      for (int i = 0; i <= 2000; ++i) {
        const double t = i / 2000.0;
        const Vec2 q = (1 - t) * (1 - t) * a + 2 * t * (1 - t) * c + t * t * b;
        nearest = std::min(nearest, (q - v).norm());
      }
      QVERIFY(nearest < 0.02);
    }
    const SeamCheck after = check_seam(ws_->garment(), ws_->garment().seams[0]);
    QVERIFY(std::abs(after.length_a_cm - seam_before) < 1e-9);
    QCOMPARE(span_points(bent, ws_->garment().seams[0].a.span).front(), Vec2(80, 10));
    // JSON keeps the flattened curve exactly; undo straightens it.
    const fs::path json = tmp_->path() / "curve.json";
    QVERIFY(ws_->save_file(json));
    const Garment saved = ws_->garment();
    ws_->undo_stack()->undo();
    QVERIFY(ws_->garment() == before);
    QVERIFY(ws_->open_file(json));
    QVERIFY(ws_->garment().pieces[1].outline == saved.pieces[1].outline);
  }

  void edits_are_undone_and_redone_exactly() {
    QUndoStack* undo = ws_->undo_stack();
    QCOMPARE(undo->count(), 0);
    // The garment after each of the edits, the first entry before any.
    std::vector<Garment> states{ws_->garment()};
    auto step = [&] { states.push_back(ws_->garment()); };
    draw_rect(10, 10, 40, 60);  // 1: draw
    step();
    draw_rect(60, 10, 90, 60);  // 2: draw
    step();
    ws_->set_tool(PatternTool::kSew);  // 3: sew
    pick_span({40, 10}, {40, 60});
    pick_span({60, 60}, {60, 10});
    step();
    ws_->reverse_seam(0);  // 4: reverse
    step();
    ws_->set_tool(PatternTool::kPin);  // 5: pin
    click_cm(20, 58);
    step();
    canvas()->select(0);  // 6: rename (the seam and the pin follow)
    QVERIFY(ws_->rename_selected("front"));
    step();
    ws_->set_tool(PatternTool::kSelect);  // 7: move by dragging
    drag_cm({75, 30}, {79, 30});
    step();
    QCOMPARE(undo->count(), 7);
    for (std::size_t i = 1; i < states.size(); ++i) QVERIFY(states[i] != states[i - 1]);
    QCOMPARE(ws_->garment().seams[0].a.piece, std::string("front"));
    // Five undone: the pattern as it was after the second edit, exactly.
    for (int i = 0; i < 5; ++i) undo->undo();
    QVERIFY(ws_->garment() == states[2]);
    QVERIFY(ws_->garment().seams.empty());
    undo->undo();
    undo->undo();
    QVERIFY(ws_->garment() == states[0]);
    // Redone: each state again, in turn.
    for (std::size_t i = 1; i < states.size(); ++i) {
      undo->redo();
      QVERIFY2(ws_->garment() == states[i], qPrintable(QString("after redo %1").arg(i)));
    }
    // A new edit after an undo drops the redo branch; mirror and duplicate undo too.
    undo->undo();
    canvas()->select(1);
    ws_->findChild<QPushButton*>("mirror-piece")->click();
    QVERIFY(ws_->garment() != states[6]);
    QVERIFY(!undo->canRedo());
    ws_->findChild<QPushButton*>("duplicate-piece")->click();
    QCOMPARE(ws_->garment().pieces.size(), 3u);
    undo->undo();
    undo->undo();
    QVERIFY(ws_->garment() == states[6]);
  }

  void save_and_reopen_cloth_and_json() {
    const Garment drawn = draw_two_sewn_rectangles();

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

    // Where a piece starts around the body: landmark, offset and wrap, set
    // in the panel, saved in the .cloth, undone as one step.
    canvas()->select(0);
    ws_->findChild<QComboBox*>("piece-start")->setCurrentText("hips_front");
    emit ws_->findChild<QComboBox*>("piece-start")
        ->activated(ws_->findChild<QComboBox*>("piece-start")->currentIndex());
    ws_->findChild<QDoubleSpinBox*>("offset-x")->setValue(4.0);
    ws_->findChild<QDoubleSpinBox*>("offset-z")->setValue(-2.5);
    ws_->findChild<QDoubleSpinBox*>("wrap-radius")->setValue(18.0);
    const Arrangement want{"hips_front", PieceSide::kFront, Vec3(4.0, 0.0, -2.5), 18.0};
    QVERIFY(ws_->garment().pieces[0].arrangement.has_value());
    QVERIFY(*ws_->garment().pieces[0].arrangement == want);
    QVERIFY(ws_->save_file(cloth));
    ws_->set_garment(Garment{});
    QVERIFY(ws_->open_file(cloth));
    QVERIFY(ws_->garment().pieces[0].arrangement.has_value());
    QVERIFY(*ws_->garment().pieces[0].arrangement == want);
    canvas()->select(0);
    ws_->set_arrangement("", Vec3::Zero(), 0.0);  // automatic again
    QVERIFY(!ws_->garment().pieces[0].arrangement.has_value());
    ws_->undo_stack()->undo();
    QVERIFY(*ws_->garment().pieces[0].arrangement == want);

    // The pieces' own fabrics go beside the file and come back with it.
    ws_->set_piece_fabrics({{"piece_1", "denim"}, {"no_such_piece", "silk_charmeuse"}});
    QCOMPARE(ws_->piece_fabrics().size(), 1u);  // only pieces of the garment
    QVERIFY(ws_->save_file(cloth));
    QVERIFY(fs::exists(piece_fabrics_file(cloth)));
    ws_->set_garment(Garment{});
    QVERIFY(ws_->piece_fabrics().empty());
    QVERIFY(ws_->open_file(cloth));
    QCOMPARE(ws_->piece_fabrics().size(), 1u);
    QCOMPARE(ws_->piece_fabrics().at("piece_1"), std::string("denim"));
    // Drape hands them on; undo takes the choice back.
    ws_->set_piece_fabrics({});
    QVERIFY(ws_->piece_fabrics().empty());
    ws_->undo_stack()->undo();
    QCOMPARE(ws_->piece_fabrics().at("piece_1"), std::string("denim"));
    QSignalSpy drape(ws_.get(), &PatternWorkspace::drape_requested);
    for (QPushButton* b : ws_->findChildren<QPushButton*>())
      if (b->text() == "Drape") b->click();
    QCOMPARE(drape.size(), 1);
    QCOMPARE(drape.at(0).at(2).value<PieceFabrics>().at("piece_1"), std::string("denim"));
    // Saved without any: the old side file goes.
    ws_->set_piece_fabrics({});
    QVERIFY(ws_->save_file(cloth));
    QVERIFY(!fs::exists(piece_fabrics_file(cloth)));

    // A file that is not a pattern: an error, the garment kept.
    const fs::path bad = tmp_->path() / "bad.cloth";
    std::ofstream(bad) << "not a cloth file\n";
    QSignalSpy errors(ws_.get(), &PatternWorkspace::error);
    QVERIFY(!ws_->open_file(bad));
    QCOMPARE(errors.size(), 1);
    QCOMPARE(ws_->garment().pieces.size(), 2u);
  }

  void save_as_dxf_keeps_the_pieces_and_says_what_it_drops() {
    const Garment drawn = draw_two_sewn_rectangles();
    const fs::path dxf = tmp_->path() / "two.dxf";
    QSignalSpy said(ws_.get(), &PatternWorkspace::status);
    QVERIFY(ws_->save_file(dxf));
    QVERIFY(!said.isEmpty());
    QVERIFY2(said.back().at(0).toString().contains("1 seam(s)"),
             qPrintable(said.back().at(0).toString()));
    ws_->set_garment(Garment{});
    QVERIFY(ws_->open_file(dxf));
    const Garment& back = ws_->garment();
    QCOMPARE(back.pieces.size(), 2u);
    QVERIFY(back.seams.empty());  // DXF-AAMA has none
    for (std::size_t i = 0; i < 2; ++i) {
      QCOMPARE(back.pieces[i].name, drawn.pieces[i].name);
      QVERIFY(back.pieces[i].outline == drawn.pieces[i].outline);  // bit for bit
    }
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
    const auto sent = drape.at(0).at(1).value<PieceTextures>();
    QCOMPARE(sent.size(), 1u);
    QCOMPARE(sent.at("bodice").width_cm, 20.0);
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
    QSignalSpy loaded(window.mapping(), &MappingWorkspace::loaded);
    window.mapping()->open_document(dir / "document.xml");
    QVERIFY(loaded.wait(30000));
    QVERIFY(!window.mapping()->document().doc().regions.empty());
    window.mapping()->document().select(0);
    const RegionSpec& r = window.mapping()->document().doc().regions[0];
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

    // The scale by two clicks: the region's left and right ends, said to be
    // 40 cm apart, make a piece 40 cm wide, its height in proportion.
    WorkView* view = window.mapping()->work_view();
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.mapping()->work_view()->fit();
    QCoreApplication::processEvents();
    const QPointF a(bounds.x, bounds.y + bounds.height / 2);
    const QPointF b(bounds.x + bounds.width, bounds.y + bounds.height / 2);
    const auto view_pos = [&](QPointF photo) { return view->mapFromScene(photo); };
    QSignalSpy measured(view, &WorkView::measured);
    // Answers the distance dialog the measure opens.
    bool answered = false;
    QTimer answer;
    answer.setInterval(20);
    connect(&answer, &QTimer::timeout, [&] {
      if (auto* d = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
        d->setDoubleValue(40.0);
        d->accept();
        answered = true;
      }
    });
    answer.start();
    emit window.pattern()->photo_piece_measure_requested();
    QCOMPARE(window.workspace(), Workspace::kMapping);
    QVERIFY(view->measuring());
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view_pos(a));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view_pos(b));
    QTRY_VERIFY(answered);
    QCOMPARE(measured.size(), 1);
    QCOMPARE(window.workspace(), Workspace::kPattern);
    const Garment& g2 = window.pattern()->garment();
    QCOMPARE(g2.pieces.size(), 2u);
    Eigen::AlignedBox2d box2;
    for (const Vec2& v : g2.pieces[1].outline) box2.extend(v);
    const double px_per_cm = bounds.width / 40.0;
    QVERIFY2(std::abs(box2.sizes().x() - 40.0) < tolerance,
             qPrintable(QString("%1 cm wide").arg(box2.sizes().x())));
    QVERIFY(std::abs(box2.sizes().y() - bounds.height / px_per_cm) < tolerance);
    // Points on one spot, or no distance: an error, no piece.
    QVERIFY(!window.piece_from_measured_region(a, a, 40.0));
    QVERIFY(!window.piece_from_measured_region(a, b, 0.0));
    QCOMPARE(window.pattern()->garment().pieces.size(), 2u);
  }
};

QTEST_MAIN(StudioPatternTest)
#include "studio_pattern_test.moc"
