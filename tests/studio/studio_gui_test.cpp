// The studio's tools, documents and window under QTest on the offscreen
// platform: a region drawn by clicks and closed, a mesh generated, points
// dragged (singly, with falloff, into a fold-over), fabrics and colours
// picked; undo and redo restore every state exactly; save and reopen give
// the same document; autosave writes the recovery file, a crash's file is
// offered at start, closing asks about unsaved work; export writes the
// full-resolution result; dropped images become catalog fabrics; the snap
// tool outlines the dress; the tools' keys and undo/redo keys work; zoom
// fits and goes to 100%; holding '\' and the split line show the original
// photo; a drag on a 12-megapixel photo shows previews and the full result
// after release.

#include <filesystem>
#include <fstream>

#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QtTest/QtTest>
#include <opencv2/imgproc.hpp>

#include "studio/bars.hpp"
#include "studio/control_box.hpp"
#include "studio/document_edits.hpp"
#include "studio/main_window.hpp"
#include "studio/recovery.hpp"
#include "studio/work_view.hpp"
#include "test_util.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;
using namespace toile;
using namespace toile::studio;

class StudioGuiTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<test::TempDir> tmp_;
  std::unique_ptr<MainWindow> window_;
  fs::path photo_;

  WorkView* view() { return window_->mapping()->work_view(); }
  StudioDocument& doc() { return window_->mapping()->document(); }

  QPoint at(cv::Point2f p) { return view()->mapFromScene(QPointF(p.x, p.y)); }
  cv::Point2f photo_at(QPoint v) {
    const QPointF p = view()->mapToScene(v);
    return {static_cast<float>(p.x()), static_cast<float>(p.y())};
  }

  void mouse(QEvent::Type type, QPoint pos, Qt::MouseButtons buttons,
             Qt::KeyboardModifiers mods = Qt::NoModifier) {
    QWidget* vp = view()->viewport();
    const Qt::MouseButton button = type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton;
    QMouseEvent e(type, QPointF(pos), vp->mapToGlobal(QPointF(pos)), button, buttons, mods);
    QApplication::sendEvent(vp, &e);
  }
  void click(QPoint pos) {
    mouse(QEvent::MouseButtonPress, pos, Qt::LeftButton);
    mouse(QEvent::MouseButtonRelease, pos, Qt::NoButton);
  }
  // Presses at `from`, moves in steps to `to`, releases there.
  void drag(QPoint from, QPoint to, Qt::KeyboardModifiers mods = Qt::NoModifier) {
    mouse(QEvent::MouseButtonPress, from, Qt::LeftButton, mods);
    for (int i = 1; i <= 5; ++i)
      mouse(QEvent::MouseMove, from + (to - from) * i / 5, Qt::LeftButton, mods);
    mouse(QEvent::MouseButtonRelease, to, Qt::NoButton, mods);
  }
  void wait_rendered() {
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mapping()->renderer().busy() && !window_->mapping()->busy(),
                             60000);
    QCoreApplication::processEvents();
  }
  // A fresh window on an untitled document of the sample photo, no regions.
  void start_on_photo(const fs::path& photo) {
    window_ = std::make_unique<MainWindow>(options());
    window_->resize(1400, 900);
    window_->show();
    QSignalSpy loaded(window_->mapping(), &MappingWorkspace::loaded);
    window_->mapping()->new_document(photo);
    QVERIFY(loaded.wait(30000));
    wait_rendered();
  }
  StudioOptions options() {
    StudioOptions o;
    o.library_dir = tmp_->path() / "library";
    o.recovery_dir = tmp_->path() / "recovery";
    o.offer_recovery = false;
    o.modal_errors = false;
    o.autosave_delay_ms = 50;
    return o;
  }
  // Draws the quadrilateral used by several tests and returns its corners as
  // the view placed them (photo pixels).
  Polygon draw_region() {
    view()->set_tool(Tool::kRegion);
    const Polygon want{{300, 300}, {470, 300}, {520, 760}, {250, 760}};
    Polygon clicked;
    for (const cv::Point2f& p : want) {
      click(at(p));
      clicked.push_back(photo_at(at(p)));
    }
    click(at(want.front()));  // on the first point: closes
    return clicked;
  }

 private slots:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    tmp_ = std::make_unique<test::TempDir>();
    photo_ = tmp_->path() / "model.png";
    save_image(photo_, make_sample_scene().photo);
    start_on_photo(photo_);
  }
  void cleanup() {
    // Nothing unsaved may hold up the close in a test.
    doc().undo_stack()->setClean();
    window_.reset();
    tmp_.reset();
  }

  void region_by_clicks_closes_on_the_first_point() {
    QCOMPARE(doc().doc().regions.size(), 0u);
    const Polygon clicked = draw_region();
    QCOMPARE(doc().doc().regions.size(), 1u);
    const RegionSpec& r = doc().doc().regions.front();
    QCOMPARE(r.shape.outline, clicked);
    QCOMPARE(doc().selected(), 0);
    QVERIFY(view()->draft().empty());
    // Its mesh covers the outline and is not bent.
    const cv::Rect2f mb = mesh_bounds(r.dest_mesh);
    const cv::Rect2f ob = polygon_bounds(r.shape.outline);
    QVERIFY(mb.x < ob.x && mb.y < ob.y && mb.br().x > ob.br().x && mb.br().y > ob.br().y);
    QCOMPARE(r.source_mesh, r.dest_mesh);
    QCOMPARE(doc().undo_stack()->count(), 1);
    // And it is mapped: the result differs from the photo inside the region.
    wait_rendered();
    QVERIFY(view()->showing_full_result());
  }

  void region_closes_with_enter_and_needs_three_points() {
    view()->set_tool(Tool::kRegion);
    click(at({300, 300}));
    click(at({400, 300}));
    QTest::keyClick(view(), Qt::Key_Return);
    QCOMPARE(doc().doc().regions.size(), 0u);  // two points are not a region
    click(at({350, 400}));
    QTest::keyClick(view(), Qt::Key_Return);
    QCOMPARE(doc().doc().regions.size(), 1u);
    QCOMPARE(doc().doc().regions[0].shape.outline.size(), 3u);
    // Esc throws a draft away.
    click(at({100, 100}));
    QTest::keyClick(view(), Qt::Key_Escape);
    QVERIFY(view()->draft().empty());
  }

  void vertices_move_insert_and_delete() {
    draw_region();
    view()->set_tool(Tool::kSelect);
    const Polygon before = doc().doc().regions[0].shape.outline;
    drag(at(before[1]), at(before[1] + cv::Point2f(30, 10)));
    const Polygon moved = doc().doc().regions[0].shape.outline;
    QCOMPARE(moved.size(), 4u);
    QVERIFY(cv::norm(moved[1] - (before[1] + cv::Point2f(30, 10))) < 2.0);
    QCOMPARE(moved[0], before[0]);
    // Double-click on the middle of edge 2–3 inserts a vertex there.
    const cv::Point2f mid = 0.5f * (moved[2] + moved[3]);
    QTest::mouseDClick(view()->viewport(), Qt::LeftButton, {}, at(mid));
    QCOMPARE(doc().doc().regions[0].shape.outline.size(), 5u);
    QVERIFY(cv::norm(doc().doc().regions[0].shape.outline[3] - mid) < 2.0);
    // Delete removes the vertex last touched.
    QTest::keyClick(view(), Qt::Key_Delete);
    QCOMPARE(doc().doc().regions[0].shape.outline, moved);
  }

  void generate_mesh_from_the_control_box() {
    draw_region();
    window_->mapping()->control_box()->set_mesh_size(3, 4);
    window_->mapping()->control_box()->generate_mesh();
    const RegionSpec& r = doc().doc().regions[0];
    QCOMPARE(r.source_mesh.rows, 3);
    QCOMPARE(r.source_mesh.cols, 4);
    QCOMPARE(r.dest_mesh, r.source_mesh);
    QCOMPARE(r.source_mesh, mesh_over_region(r.shape, r.feather_px, 3, 4));
  }

  void drag_a_mesh_point() {
    draw_region();
    view()->set_tool(Tool::kMesh);
    const ControlMesh before = doc().doc().regions[0].dest_mesh;
    const QPoint from = at(before.at(2, 2));
    const QPoint to = from + QPoint(12, 8);
    const int steps = doc().undo_stack()->count();
    drag(from, to);
    const ControlMesh after = doc().doc().regions[0].dest_mesh;
    const cv::Point2f delta = photo_at(to) - photo_at(from);
    QVERIFY(cv::norm(after.at(2, 2) - (before.at(2, 2) + delta)) < 1e-3);
    for (std::size_t i = 0; i < after.points.size(); ++i) {
      if (i != static_cast<std::size_t>(2 * before.cols + 2))
        QCOMPARE(after.points[i], before.points[i]);
    }
    QCOMPARE(doc().doc().regions[0].source_mesh, before);  // the source stays
    QCOMPARE(doc().undo_stack()->count(), steps + 1);      // the whole drag is one step
    QVERIFY(!view()->last_drag_refused());
  }

  void drag_with_falloff_moves_neighbours_less() {
    draw_region();
    view()->set_tool(Tool::kMesh);
    auto* falloff = window_->mapping()->control_box()->findChildren<QDoubleSpinBox*>().last();
    QVERIFY(falloff->specialValueText() == "off");
    falloff->setValue(150);
    const ControlMesh before = doc().doc().regions[0].dest_mesh;
    const QPoint from = at(before.at(2, 2));
    drag(from, from + QPoint(0, 10));
    const ControlMesh after = doc().doc().regions[0].dest_mesh;
    const float moved = after.at(2, 2).y - before.at(2, 2).y;
    const float neighbour = after.at(2, 1).y - before.at(2, 1).y;
    QVERIFY(moved > 0);
    QVERIFY(neighbour > 0 && neighbour < moved);
    QCOMPARE(after.at(0, 0), before.at(0, 0));  // beyond the radius
  }

  void several_points_drag_together() {
    draw_region();
    view()->set_tool(Tool::kMesh);
    const ControlMesh before = doc().doc().regions[0].dest_mesh;
    click(at(before.at(1, 1)));
    mouse(QEvent::MouseButtonPress, at(before.at(1, 2)), Qt::LeftButton, Qt::ShiftModifier);
    mouse(QEvent::MouseButtonRelease, at(before.at(1, 2)), Qt::NoButton, Qt::ShiftModifier);
    QCOMPARE(view()->selected_points().size(), 2u);
    const QPoint from = at(before.at(1, 1));
    drag(from, from + QPoint(0, 9));
    const ControlMesh after = doc().doc().regions[0].dest_mesh;
    QVERIFY(after.at(1, 1).y > before.at(1, 1).y);
    QCOMPARE(after.at(1, 2).y - before.at(1, 2).y, after.at(1, 1).y - before.at(1, 1).y);
    QCOMPARE(after.at(1, 3), before.at(1, 3));
  }

  void fold_over_is_refused() {
    draw_region();
    view()->set_tool(Tool::kMesh);
    const ControlMesh before = doc().doc().regions[0].dest_mesh;
    // Past its right-hand neighbour, twice the spacing.
    const cv::Point2f target = before.at(2, 2) + 2.0f * (before.at(2, 3) - before.at(2, 2));
    drag(at(before.at(2, 2)), at(target));
    QVERIFY(view()->last_drag_refused());
    const ControlMesh after = doc().doc().regions[0].dest_mesh;
    QVERIFY(!find_fold_over(after, false));
    QVERIFY(after.at(2, 2).x > before.at(2, 2).x);  // it went as far as it could
    QVERIFY(after.at(2, 2).x < after.at(2, 3).x);
  }

  void pick_a_fabric_and_a_colour() {
    draw_region();
    FabricBar* bar = window_->mapping()->fabric_bar();
    int stripes = -1;
    for (std::size_t i = 0; i < bar->fabrics().size(); ++i) {
      if (bar->fabrics()[i].name == "stripes") stripes = static_cast<int>(i);
    }
    QVERIFY(stripes >= 0);
    bar->pick(stripes);
    const MappingDocument& d = doc().doc();
    const FabricRef* f = d.find_fabric(d.regions[0].fabric_id);
    QVERIFY(f != nullptr);
    QCOMPARE(f->href, std::string("fabric:stripes"));  // a catalog reference
    QVERIFY(!d.regions[0].color);
    // It loads as the catalog's procedural stripes.
    QCOMPARE(cv::norm(doc().fabrics().at(f->id).bgr, make_procedural_fabric("stripes").bgr,
                      cv::NORM_INF),
             0.0);
    wait_rendered();
    emit window_->mapping()->color_bar()->color_picked(QColor("#1d3557"));
    QCOMPARE(doc().doc().regions[0].color, std::optional<cv::Vec3b>(cv::Vec3b(0x57, 0x35, 0x1d)));
    QVERIFY(doc().doc().regions[0].fabric_id.empty());
  }

  void undo_and_redo_restore_every_state_exactly() {
    std::vector<MappingDocument> states{doc().doc()};
    draw_region();
    states.push_back(doc().doc());
    window_->mapping()->control_box()->set_mesh_size(4, 3);
    window_->mapping()->control_box()->generate_mesh();
    states.push_back(doc().doc());
    view()->set_tool(Tool::kMesh);
    const QPoint from = at(doc().doc().regions[0].dest_mesh.at(1, 1));
    drag(from, from + QPoint(7, -5));
    states.push_back(doc().doc());
    window_->mapping()->fabric_bar()->pick(0);
    states.push_back(doc().doc());
    doc().edit_selected("scale", [](RegionSpec& r) { r.placement.px_per_cm = 3.25; });
    states.push_back(doc().doc());
    QCOMPARE(doc().undo_stack()->count(), static_cast<int>(states.size()) - 1);
    for (std::size_t i = states.size() - 1; i-- > 0;) {
      doc().undo_stack()->undo();
      QVERIFY2(doc().doc() == states[i], qPrintable(QString("undo to state %1").arg(i)));
    }
    for (std::size_t i = 1; i < states.size(); ++i) {
      doc().undo_stack()->redo();
      QVERIFY2(doc().doc() == states[i], qPrintable(QString("redo to state %1").arg(i)));
    }
    wait_rendered();
  }

  void save_reopen_compare() {
    draw_region();
    window_->mapping()->fabric_bar()->pick(0);
    view()->set_tool(Tool::kMesh);
    const QPoint from = at(doc().doc().regions[0].dest_mesh.at(1, 1));
    drag(from, from + QPoint(6, 4));
    const MappingDocument saved = doc().doc();
    fs::create_directories(tmp_->path() / "looks");
    const fs::path file = tmp_->path() / "looks" / "look.xml";
    QVERIFY(window_->mapping()->save_to(file));
    QVERIFY(!doc().modified());
    // The file names the photo relative to its own folder.
    QCOMPARE(load_mapping_document(file).photo_href, std::string("../model.png"));
    // Opened again in a second window, it is the same document.
    MainWindow other(options());
    QSignalSpy loaded(other.mapping(), &MappingWorkspace::loaded);
    other.mapping()->open_document(file);
    QVERIFY(loaded.wait(30000));
    QVERIFY(other.mapping()->document().doc() == saved);
    QCOMPARE(other.mapping()->document().file(), file);
    other.mapping()->renderer().wait_idle();
  }

  void open_error_keeps_the_document() {
    draw_region();
    const MappingDocument before = doc().doc();
    const fs::path bad = tmp_->path() / "bad.xml";
    {
      std::ofstream(bad) << "<toile-mapping version=\"2\"><photo href=\"x.png\"/></toile-mapping>";
    }
    window_->mapping()->open_document(bad);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mapping()->busy(), 20000);
    QVERIFY(doc().doc() == before);
    QVERIFY(
        window_->statusBar()->currentMessage().contains("unsupported mapping document version"));
  }

  void autosave_writes_and_save_clears_the_recovery_file() {
    const fs::path rec =
        tmp_->path() / "recovery" /
        ("recovery-" + std::to_string(QCoreApplication::applicationPid()) + ".xml");
    draw_region();
    QTRY_VERIFY_WITH_TIMEOUT(fs::exists(rec), 5000);
    QVERIFY(load_mapping_document(rec) == doc().doc());
    QVERIFY(window_->mapping()->save_to(tmp_->path() / "saved.xml"));
    QVERIFY(!fs::exists(rec));
  }

  void export_writes_the_full_resolution_result() {
    draw_region();
    window_->mapping()->fabric_bar()->pick(0);
    const fs::path out = tmp_->path() / "result.jpg";
    QSignalSpy exported(window_->mapping(), &MappingWorkspace::exported);
    window_->mapping()->export_to(out);
    QVERIFY(exported.wait(60000));
    QCOMPARE(exported.front().front().toBool(), true);
    const cv::Mat img = load_image(out);
    QCOMPARE(img.cols, doc().photo().cols);
    QCOMPARE(img.rows, doc().photo().rows);
    // The region is mapped: it differs from the photo there, not outside.
    cv::Mat diff;
    cv::absdiff(img, doc().photo(), diff);
    QVERIFY(cv::mean(diff(cv::Rect(330, 400, 120, 200)))[0] > 10.0);
    QVERIFY(cv::mean(diff(cv::Rect(20, 20, 100, 100)))[0] < 3.0);  // JPEG noise only
  }

  void dropped_image_becomes_a_catalog_fabric() {
    draw_region();
    FabricBar* bar = window_->mapping()->fabric_bar();
    const std::size_t before = bar->fabrics().size();
    const fs::path denim = tmp_->path() / "selvedge.png";
    cv::Mat img(64, 64, CV_8UC3, cv::Scalar(120, 60, 30));
    cv::line(img, {0, 0}, {63, 63}, cv::Scalar(200, 180, 160), 3);
    save_image(denim, img);
    bar->add_files({QString::fromStdString(denim.string())});
    QCOMPARE(bar->fabrics().size(), before + 1);
    const FabricAsset& added = bar->fabrics().back();
    QCOMPARE(added.name, std::string("selvedge"));
    // The document names it in the catalog, which keeps its own copy of the
    // file, with the same pixels.
    QCOMPARE(added.ref.href, std::string("fabric:selvedge"));
    bar->pick(static_cast<int>(bar->fabrics().size()) - 1);
    const std::string id = doc().doc().regions[0].fabric_id;
    QCOMPARE(doc().doc().find_fabric(id)->href, added.ref.href);
    cv::Mat diff;
    cv::absdiff(doc().fabrics().at(id).bgr, img, diff);
    QCOMPARE(cv::countNonZero(diff.reshape(1)), 0);
    // A file that is not an image is refused with a message, nothing added.
    const fs::path junk = tmp_->path() / "junk.png";
    std::ofstream(junk) << "not an image";
    bar->add_files({QString::fromStdString(junk.string())});
    QCOMPARE(bar->fabrics().size(), before + 1);
    QVERIFY(window_->statusBar()->currentMessage().contains("junk.png"));
  }

  void snap_tool_outlines_the_dress() {
    view()->set_tool(Tool::kSnap);
    QSignalSpy snapped(window_->mapping(), &MappingWorkspace::snapped);
    drag(at({190, 220}), at({580, 840}));
    QVERIFY(snapped.wait(30000));
    QCOMPARE(snapped.front().front().toBool(), true);
    QCOMPARE(doc().doc().regions.size(), 1u);
    // The snapped outline hugs the dress (its bounds within 20 px of the
    // sample document's outline), not the rectangle.
    const cv::Rect2f got = polygon_bounds(doc().doc().regions[0].shape.outline);
    const cv::Rect2f want = polygon_bounds(make_sample_scene().document.regions[0].shape.outline);
    QVERIFY2(
        std::abs(got.x - want.x) < 20 && std::abs(got.br().x - want.br().x) < 20 &&
            std::abs(got.y - want.y) < 20 && std::abs(got.br().y - want.br().y) < 20,
        qPrintable(QString("%1 %2 %3 %4").arg(got.x).arg(got.y).arg(got.width).arg(got.height)));
  }

  void recovery_is_offered_after_a_crash() {
    // What a crashed studio left: its recovery file, under a pid no process has.
    MappingDocument crashed = doc().doc();
    crashed.regions.push_back(make_region({{300, 300}, {470, 300}, {400, 700}}, "lost work",
                                          doc().photo().size(), "", cv::Vec3b(10, 200, 30)));
    RecoveryStore(tmp_->path() / "recovery", 99999999).write(crashed, tmp_->path() / "look.xml");
    StudioOptions o = options();
    o.offer_recovery = true;
    // Answers the question when it comes.
    bool asked = false;
    QTimer answer;
    connect(&answer, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        asked = true;
        box->button(QMessageBox::Yes)->click();
      }
    });
    answer.start(20);
    MainWindow recovered(o);
    QTRY_VERIFY_WITH_TIMEOUT(asked, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(recovered.mapping()->document().doc() == crashed, 10000);
    QVERIFY(recovered.mapping()->document().modified());
    QCOMPARE(recovered.mapping()->document().file(), tmp_->path() / "look.xml");
    // The crashed process's file is gone; the recovery is this process's now.
    QVERIFY(!fs::exists(tmp_->path() / "recovery" / "recovery-99999999.xml"));
    recovered.mapping()->document().undo_stack()->setClean();
    recovered.mapping()->renderer().wait_idle();
  }

  void tool_shortcuts() {
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    view()->setFocus();
    const std::pair<Qt::Key, Tool> keys[] = {{Qt::Key_R, Tool::kRegion},
                                             {Qt::Key_M, Tool::kMesh},
                                             {Qt::Key_G, Tool::kSnap},
                                             {Qt::Key_H, Tool::kPan},
                                             {Qt::Key_V, Tool::kSelect}};
    for (const auto& [key, tool] : keys) {
      QTest::keyClick(view(), key);
      QCOMPARE(view()->tool(), tool);
    }
    // Undo and redo by their standard keys.
    draw_region();
    view()->set_tool(Tool::kSelect);
    QTest::keyClick(view(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc().doc().regions.size(), 0u);
    QTest::keyClick(view(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(doc().doc().regions.size(), 1u);
  }

  void zoom_fit_and_actual_size() {
    view()->fit();
    const double fitted = view()->zoom();
    // The whole photo is in view, and fills it along one side.
    const QRect shown = view()->mapFromScene(view()->sceneRect()).boundingRect();
    QVERIFY(view()->viewport()->rect().contains(shown));
    QVERIFY(shown.height() > view()->viewport()->height() * 0.85 ||
            shown.width() > view()->viewport()->width() * 0.85);
    view()->actual_size();
    QCOMPARE(view()->zoom(), 1.0);
    // The wheel zooms in about the cursor.
    const QPoint centre = view()->viewport()->rect().center();
    QWheelEvent wheel(centre, view()->viewport()->mapToGlobal(centre), {}, {0, 240}, Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view()->viewport(), &wheel);
    QVERIFY(view()->zoom() > 1.3);
    view()->fit();
    QCOMPARE(view()->zoom(), fitted);
  }

  void compare_shows_the_original() {
    draw_region();
    window_->mapping()->fabric_bar()->pick(0);
    wait_rendered();
    doc().select(-1);  // no tinted selection over the region
    view()->set_show_regions(false);
    // Mean saturation of the view at a photo point: the mapped plaid is
    // coloured, the photo's dress white.
    auto saturation = [&](cv::Point2f p) {
      QCoreApplication::processEvents();
      const QImage shot = view()->viewport()->grab().toImage();
      const QPoint c = at(p);
      double sum = 0;
      int n = 0;
      for (int dy = -12; dy <= 12; dy += 3)
        for (int dx = -12; dx <= 12; dx += 3, ++n)
          sum += shot.pixelColor(c + QPoint(dx, dy)).hsvSaturationF();
      return sum / n;
    };
    const cv::Point2f left(340, 600), right(430, 600);  // either side of the photo's middle
    const double mapped = saturation(left);
    QVERIFY(mapped > 0.2);
    QTest::keyPress(view(), Qt::Key_Backslash);
    QVERIFY(saturation(left) < 0.08);  // held: the original
    QTest::keyRelease(view(), Qt::Key_Backslash);
    QCOMPARE(saturation(left), mapped);
    // Split at the middle: mapped on the left, the original on the right.
    view()->set_split(true);
    QCOMPARE(saturation(left), mapped);
    QVERIFY(saturation(right) < 0.08);
  }

  void closing_with_unsaved_changes_asks_first() {
    draw_region();
    const fs::path rec =
        tmp_->path() / "recovery" /
        ("recovery-" + std::to_string(QCoreApplication::applicationPid()) + ".xml");
    QTRY_VERIFY_WITH_TIMEOUT(fs::exists(rec), 5000);
    QMessageBox::StandardButton reply = QMessageBox::Cancel;
    QString question;
    QTimer answer;
    connect(&answer, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        question = box->text();
        box->button(reply)->click();
      }
    });
    answer.start(20);
    // Cancel: the window stays, with its work.
    QVERIFY(!window_->close());
    QVERIFY(question.contains("not saved"));
    QVERIFY(window_->isVisible());
    QCOMPARE(doc().doc().regions.size(), 1u);
    QVERIFY(fs::exists(rec));
    // Discard: it closes, and a clean exit leaves no recovery file.
    reply = QMessageBox::Discard;
    QVERIFY(window_->close());
    QVERIFY(!fs::exists(rec));
  }

  void large_photo_drag_previews_then_renders_full() {
    // A 12-megapixel photo: the sample scaled to 3000 × 4000.
    cv::Mat big;
    cv::resize(make_sample_scene().photo, big, cv::Size(3000, 4000), 0, 0, cv::INTER_CUBIC);
    const fs::path big_photo = tmp_->path() / "big.png";
    save_image(big_photo, big);
    start_on_photo(big_photo);
    MappingDocument d = doc().doc();
    d.regions.push_back(make_region({{1200, 1100}, {1800, 1100}, {2000, 3000}, {1000, 3000}},
                                    "dress", big.size(), "", cv::Vec3b(40, 60, 200)));
    doc().edit(d, "region", MergeKey::kNone, 0);
    wait_rendered();
    QVERIFY(view()->showing_full_result());
    view()->set_tool(Tool::kMesh);
    const QPoint from = at(doc().doc().regions[0].dest_mesh.at(2, 2));
    mouse(QEvent::MouseButtonPress, from, Qt::LeftButton);
    mouse(QEvent::MouseMove, from + QPoint(6, 3), Qt::LeftButton);
    // While the button is held, what arrives is the preview.
    QSignalSpy rendered(&window_->mapping()->renderer(), &RenderService::rendered);
    QVERIFY(rendered.wait(30000));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->mapping()->renderer().busy(), 30000);
    QVERIFY(!view()->showing_full_result());
    mouse(QEvent::MouseButtonRelease, from + QPoint(6, 3), Qt::NoButton);
    wait_rendered();
    QVERIFY(view()->showing_full_result());
  }
};

QTEST_MAIN(StudioGuiTest)
#include "studio_gui_test.moc"
