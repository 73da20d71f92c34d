#include "toile/image/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile {
namespace {

std::vector<unsigned char> encode(const cv::Mat& img, const std::string& ext) {
  std::vector<unsigned char> out;
  cv::imencode(ext, img, out);
  return out;
}

cv::Mat pattern(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<cv::Vec3b>(y, x) = {uchar(x * 7), uchar(y * 13), uchar((x ^ y) * 3)};
  return img;
}

TEST(ImageIo, SniffsEveryFormatsSizeFromTheHeader) {
  const cv::Mat img = pattern(37, 21);
  for (const char* ext : {".png", ".jpg", ".bmp", ".tiff", ".webp"}) {
    EXPECT_EQ(sniff_image_size(encode(img, ext)), cv::Size(37, 21)) << ext;
  }
  std::vector<int> lossless{cv::IMWRITE_WEBP_QUALITY, 101};  // above 100: VP8L
  std::vector<unsigned char> vp8l;
  ASSERT_TRUE(cv::imencode(".webp", img, vp8l, lossless));
  EXPECT_EQ(std::string(vp8l.begin() + 12, vp8l.begin() + 16), "VP8L");
  EXPECT_EQ(sniff_image_size(vp8l), cv::Size(37, 21));
  // A big-endian TIFF, by hand: one IFD with ImageWidth 300 (SHORT) and
  // ImageLength 70000 (LONG).
  const std::vector<unsigned char> tiff{'M', 'M', 0, 42, 0, 0, 0, 8, 0, 2,  //
                                        1,   0,   0, 3,  0, 0, 0, 1, 1, 44, 0,  0,
                                        1,   1,   0, 4,  0, 0, 0, 1, 0, 1,  17, 112};
  EXPECT_EQ(sniff_image_size(tiff), cv::Size(300, 70000));
  const std::vector<unsigned char> junk{'h', 'e', 'l', 'l', 'o'};
  EXPECT_FALSE(sniff_image_size(junk).has_value());
}

TEST(ImageIo, RejectsEmptyTruncatedTextAndHugeImagesWithTheirName) {
  EXPECT_THROW(decode_image({}, "empty.png"), InputError);
  std::vector<unsigned char> png = encode(pattern(64, 64), ".png");
  png.resize(png.size() / 2);
  try {
    decode_image(png, "half.png");
    FAIL() << "truncated PNG decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("half.png"), std::string::npos);
  }
  const std::string text = "this is not a jpeg";
  EXPECT_THROW(
      decode_image({reinterpret_cast<const unsigned char*>(text.data()), text.size()}, "photo.jpg"),
      InputError);
  // Found by fuzzing, each refused with a message naming it: a 52-byte BMP
  // whose header claims 141312 × 6144 pixels (OpenCV allocated 2.6 GB), a
  // "WebP" whose first chunk is not VP8, VP8L or VP8X (10 s, gigabytes), and
  // one whose VP8L header libwebp cannot read, with "DICM" at byte 128
  // (OpenCV handed it to GDCM, which took over 2 GB).
  const auto expect_refused = [](const std::string& input, const std::string& name,
                                 const std::string& message) {
    const std::string bytes =
        read_file(std::string(TOILE_SOURCE_DIR) + "/tests/fuzz/regressions/image/" + input);
    try {
      decode_image({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}, name);
      ADD_FAILURE() << input << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name + ": " + message), std::string::npos) << e.what();
    }
  };
  expect_refused("huge-bmp-header.bmp", "huge.bmp", "image header declares 141312 x 6144 pixels");
  expect_refused("webp-unknown-first-chunk.webp", "odd.webp", "not a readable WebP");
  expect_refused("webp-unreadable-header-dicom-at-128.webp", "dicom.webp",
                 "not a readable WebP (libwebp cannot read its header)");
  // A valid PNG header claiming 30000 × 30000 must be refused before decoding.
  std::vector<unsigned char> huge = encode(pattern(8, 8), ".png");
  const unsigned char dim[4] = {0x00, 0x00, 0x75, 0x30};  // 30000
  std::copy(dim, dim + 4, huge.begin() + 16);
  std::copy(dim, dim + 4, huge.begin() + 20);
  try {
    decode_image(huge, "huge.png");
    FAIL() << "huge header accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("30000 x 30000"), std::string::npos) << e.what();
  }
}

TEST(ImageIo, SavesAtomicallyAndRoundTripsPngExactly) {
  const test::TempDir dir;
  const auto path = dir.path() / "out.png";
  const cv::Mat img = pattern(50, 30);
  save_image(path, img);
  EXPECT_EQ(cv::norm(load_image(path), img, cv::NORM_INF), 0.0);
  save_image(path, pattern(10, 10));  // replacing keeps no temporary behind
  EXPECT_EQ(load_image(path).size(), cv::Size(10, 10));
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  EXPECT_THROW(save_image(dir.path() / "missing" / "x.png", img), OutputError);
  EXPECT_THROW(load_image(dir.path() / "nope.png"), InputError);
}

}  // namespace
}  // namespace toile
