// Where the studio writes (issue 23): Save, Export, and the PNGs of Export
// views and --screenshot, into a regular file, a link, a FIFO, a character
// device of our own and a directory, through the window as a user's command
// runs them (offscreen platform).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <QApplication>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>

#include "save_targets.hpp"
#include "studio/image_convert.hpp"
#include "studio/main_window.hpp"
#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

class StudioSave : public ::testing::Test {
 protected:
  void SetUp() override {
    save_image(photo_, make_sample_scene().photo);
    StudioOptions o;
    o.library_dir = tmp_ / "library";
    o.recovery_dir = tmp_ / "recovery";
    o.offer_recovery = false;
    o.modal_errors = false;
    window_ = std::make_unique<MainWindow>(o);
    QSignalSpy loaded(window_->mapping(), &MappingWorkspace::loaded);
    window_->mapping()->new_document(photo_);
    ASSERT_TRUE(loaded.wait(30000));
  }
  void TearDown() override {
    window_->mapping()->renderer().wait_idle();
    window_.reset();
  }
  std::string status() const { return window_->statusBar()->currentMessage().toStdString(); }

  test::TempDir tmp_;
  fs::path photo_ = tmp_ / "model.png";
  std::unique_ptr<MainWindow> window_;
};

bool decodes_to_size(const std::string& bytes, cv::Size size) {
  try {
    return !bytes.empty() &&
           decode_image({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()},
                        "output")
                   .size() == size;
  } catch (const InputError&) {
    return false;
  }
}

TEST_F(StudioSave, SaveTreatsEveryTargetAsItIs) {
  const test::SaveWriter writer{
      "studio Save", ".xml",
      [&](const fs::path& p) { return window_->mapping()->save_to(p) ? std::string() : status(); },
      [](const std::string& b) { return b.find("</toile-mapping>") != std::string::npos; }};
  test::expect_every_target_handled(writer);
}

TEST_F(StudioSave, ExportTreatsEveryTargetAsItIs) {
  const cv::Size size = window_->mapping()->document().photo().size();
  const test::SaveWriter writer{
      "studio Export", ".png",
      [&](const fs::path& p) {
        QSignalSpy exported(window_->mapping(), &MappingWorkspace::exported);
        window_->mapping()->export_to(p);
        if (!exported.wait(60000)) return std::string("no answer");
        return exported.front().front().toBool() ? std::string() : status();
      },
      [&](const std::string& b) { return decodes_to_size(b, size); }};
  test::expect_every_target_handled(writer);
}

// Export views and --screenshot write their PNGs through save_png.
TEST(StudioSavePng, TreatsEveryTargetAsItIs) {
  QImage image(40, 30, QImage::Format_RGB888);
  image.fill(QColor(200, 40, 10));
  const test::SaveWriter writer{"studio PNG (views, screenshot)", ".png",
                                [&](const fs::path& p) {
                                  try {
                                    save_png(image, p);
                                    return std::string();
                                  } catch (const OutputError& e) {
                                    return std::string(e.what());
                                  }
                                },
                                [](const std::string& b) {
                                  return decodes_to_size(b, {40, 30});
                                }};
  test::expect_every_target_handled(writer);
}

}  // namespace
}  // namespace toile::studio

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
