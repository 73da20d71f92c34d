// toile-studio --screenshot under xvfb-run (the xcb platform, a real X
// server): the whole window with the sample photo mapped, checked for what
// a person would see: a window-sized picture, the dark panels, the photo in
// the work window and the plaid mapped on the dress; and --drape, the 3D
// workspace with the sample dress draped on the avatar.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "test_util.hpp"
#include "toile/image/image_io.hpp"

namespace fs = std::filesystem;

namespace toile {
namespace {

TEST(StudioScreenshot, WholeWindowWithAMappedPhoto) {
  test::TempDir dir;
  const fs::path png = dir / "studio.png";
  const std::string env =
      "env -u QT_QPA_PLATFORM QT_QPA_PLATFORM=xcb TOILE_STUDIO_LIBRARY=" +
      (dir / "library").string() + " TOILE_STUDIO_RECOVERY=" + (dir / "recovery").string() +
      " XDG_RUNTIME_DIR=" + dir.path().string() + " XDG_CONFIG_HOME=" + dir.path().string() +
      " LSAN_OPTIONS=suppressions=" + TOILE_LSAN_SUPP;
  const std::string cmd = env + " xvfb-run -a -s '-screen 0 1920x1200x24' " + TOILE_STUDIO +
                          " --size 1600x1000 --screenshot " + png.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat shot = load_image(png);
  ASSERT_EQ(shot.cols, 1600);
  ASSERT_EQ(shot.rows, 1000);
  // Not blank: many distinct grey levels and real contrast.
  cv::Mat grey;
  cv::cvtColor(shot, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 25.0);
  int hist[256] = {};
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) ++hist[grey.at<uchar>(y, x)];
  EXPECT_GT(std::count_if(std::begin(hist), std::end(hist), [](int n) { return n > 50; }), 100);
  // The panels are dark (the theme), the photo's backdrop light.
  EXPECT_LT(cv::mean(grey(cv::Rect(0, 0, 1600, 30)))[0], 80.0);
  // The plaid on the dress: saturated red and green pixels, which the
  // white dress of the bare photo does not have.
  cv::Mat hsv;
  cv::cvtColor(shot, hsv, cv::COLOR_BGR2HSV);
  cv::Mat red, green;
  cv::inRange(hsv, cv::Scalar(160, 90, 60), cv::Scalar(180, 255, 255), red);
  cv::inRange(hsv, cv::Scalar(45, 60, 40), cv::Scalar(90, 255, 255), green);
  EXPECT_GT(cv::countNonZero(red), 3000);
  EXPECT_GT(cv::countNonZero(green), 1000);
}

// toile-studio --drape SAMPLE --simulate --screenshot: the 3D workspace
// with the sample dress draped on the avatar, the whole window written.
TEST(StudioScreenshot, DrapeSimulatesTheSampleAndWritesTheWindow) {
  // Also: the 3D view's GL driver (Mesa's llvmpipe, loaded with dlopen)
  // leaks a little at exit, and LeakSanitizer cannot name the library for
  // its suppression (the frames come unsymbolized).
  TOILE_SKIP_UNDER_SANITIZERS("a whole drape in the GL view");
  test::TempDir dir;
  const fs::path png = dir / "drape.png";
  const std::string cmd =
      "env -u QT_QPA_PLATFORM QT_QPA_PLATFORM=xcb TOILE_STUDIO_LIBRARY=" +
      (dir / "library").string() + " TOILE_STUDIO_RECOVERY=" + (dir / "recovery").string() +
      " XDG_RUNTIME_DIR=" + dir.path().string() + " XDG_CONFIG_HOME=" + dir.path().string() +
      " LSAN_OPTIONS=suppressions=" + TOILE_LSAN_SUPP +
      " xvfb-run -a -s '-screen 0 1920x1200x24' " + TOILE_STUDIO +
      " --drape sleeveless_dress --simulate --size 1400x900 --screenshot " + png.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat shot = load_image(png);
  ASSERT_EQ(shot.cols, 1400);
  ASSERT_EQ(shot.rows, 900);
  // The garment's teal and the body's skin, in the view right of the panel.
  cv::Mat hsv, garment, skin;
  cv::cvtColor(shot(cv::Rect(320, 80, 1080, 780)), hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, cv::Scalar(85, 90, 40), cv::Scalar(105, 255, 255), garment);
  cv::inRange(hsv, cv::Scalar(0, 15, 120), cv::Scalar(25, 110, 255), skin);
  EXPECT_GT(cv::countNonZero(garment), 20000);
  EXPECT_GT(cv::countNonZero(skin), 5000);
}

// A garment that is neither a sample nor a readable file: exit 1 and why.
TEST(StudioScreenshot, DrapeOfAMissingPatternFails) {
  test::TempDir dir;
  const std::string cmd = "env -u QT_QPA_PLATFORM QT_QPA_PLATFORM=xcb TOILE_STUDIO_LIBRARY=" +
                          (dir / "library").string() + " XDG_RUNTIME_DIR=" + dir.path().string() +
                          " LSAN_OPTIONS=suppressions=" + TOILE_LSAN_SUPP + " xvfb-run -a " +
                          TOILE_STUDIO + " --drape " + (dir / "nope.cloth").string() +
                          " --screenshot " + (dir / "x.png").string() + " 2>" +
                          (dir / "err.txt").string();
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  std::ifstream err(dir / "err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("nope.cloth"), std::string::npos) << text;
}

TEST(StudioScreenshot, BadDocumentFailsWithAMessage) {
  test::TempDir dir;
  const fs::path doc = dir / "missing.xml";
  const std::string cmd = std::string("QT_QPA_PLATFORM=offscreen TOILE_STUDIO_LIBRARY=") +
                          (dir / "library").string() + " XDG_RUNTIME_DIR=" + dir.path().string() +
                          " " + TOILE_STUDIO + " " + doc.string() + " --screenshot " +
                          (dir / "x.png").string() + " 2>" + (dir / "err.txt").string();
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  // The reason, naming the file, instead of a dialog nobody sees.
  std::ifstream err(dir / "err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("missing.xml: no such file"), std::string::npos) << text;
}

}  // namespace
}  // namespace toile
