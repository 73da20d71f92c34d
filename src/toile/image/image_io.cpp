#include "toile/image/image_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
std::uint16_t be16(const unsigned char* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

std::optional<cv::Size> sniff_png(std::span<const unsigned char> b) {
  static constexpr std::array<unsigned char, 8> kSignature{0x89, 'P',  'N',  'G',
                                                           '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(kSignature.begin(), kSignature.end(), b.begin())) return {};
  if (!std::equal(b.begin() + 12, b.begin() + 16, "IHDR")) return {};
  const std::uint32_t w = be32(&b[16]), h = be32(&b[20]);
  return cv::Size(static_cast<int>(std::min<std::uint32_t>(w, 1u << 30)),
                  static_cast<int>(std::min<std::uint32_t>(h, 1u << 30)));
}

std::optional<cv::Size> sniff_jpeg(std::span<const unsigned char> b) {
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return {};
  std::size_t pos = 2;
  while (pos + 4 <= b.size()) {
    if (b[pos] != 0xFF) return {};
    const unsigned char marker = b[pos + 1];
    if (marker == 0xFF) {  // fill byte
      ++pos;
      continue;
    }
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      pos += 2;
      continue;
    }
    const std::size_t len = be16(&b[pos + 2]);
    const bool start_of_frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) {
      if (pos + 9 > b.size()) return {};
      return cv::Size(be16(&b[pos + 7]), be16(&b[pos + 5]));
    }
    if (len < 2) return {};
    pos += 2 + len;
  }
  return {};
}

bool jpeg_like(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".jpg" || ext == ".jpeg";
}

}  // namespace

std::optional<cv::Size> sniff_image_size(std::span<const unsigned char> bytes) {
  if (auto s = sniff_png(bytes)) return s;
  return sniff_jpeg(bytes);
}

namespace {

// OpenCV's own checks for formats without a header sniffer here (BMP, TIFF,
// WebP…): the same pixel limit, set before its first decode, and no log
// lines of its own on stderr.
void configure_decoders() {
  static const bool configured = [] {
    setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(kMaxImagePixels).c_str(), 0);
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)configured;
}

// Whether the bytes start like one of the formats Toile reads. Debian's
// OpenCV also hands unknown data to GDAL and GDCM, whose readers abort the
// process on some malformed files (a 40-byte "NITF" file hit an assertion
// in GDCM; found by fuzzing): only these formats reach cv::imdecode.
bool has_supported_signature(std::span<const unsigned char> b) {
  const auto starts = [&](std::string_view magic, std::size_t at = 0) {
    return b.size() >= at + magic.size() &&
           std::equal(magic.begin(), magic.end(), b.begin() + static_cast<std::ptrdiff_t>(at),
                      [](char m, unsigned char c) { return static_cast<unsigned char>(m) == c; });
  };
  return starts("\x89PNG\r\n\x1a\n") || starts("\xff\xd8\xff") || starts("BM") ||
         starts(std::string_view("II*\0", 4)) || starts(std::string_view("MM\0*", 4)) ||
         (starts("RIFF") && starts("WEBP", 8));
}

}  // namespace

cv::Mat decode_image(std::span<const unsigned char> bytes, const std::string& name) {
  configure_decoders();
  if (bytes.empty()) throw InputError(name + ": empty file, expected an image");
  if (!has_supported_signature(bytes)) {
    throw InputError(name + ": not a readable image (not PNG, JPEG, TIFF, BMP or WebP)");
  }
  if (auto size = sniff_image_size(bytes)) {
    if (size->width <= 0 || size->height <= 0) {
      throw InputError(name + ": image header declares an empty image (" +
                       std::to_string(size->width) + " x " + std::to_string(size->height) + ")");
    }
    if (size->width > kMaxImageSide || size->height > kMaxImageSide ||
        std::int64_t{size->width} * size->height > kMaxImagePixels) {
      throw InputError(name + ": image header declares " + std::to_string(size->width) + " x " +
                       std::to_string(size->height) + " pixels, more than the limit of " +
                       std::to_string(kMaxImagePixels / 1'000'000) + " megapixels");
    }
  }
  cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1,
                  const_cast<unsigned char*>(bytes.data()));
  cv::Mat image;
  try {
    image = cv::imdecode(encoded, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode image: " + e.what());
  }
  if (image.empty()) {
    throw InputError(name + ": not a readable image (unknown format, or truncated data)");
  }
  if (std::int64_t{image.cols} * image.rows > kMaxImagePixels) {
    throw InputError(name + ": image is larger than the limit of " +
                     std::to_string(kMaxImagePixels / 1'000'000) + " megapixels");
  }
  return image;
}

cv::Mat load_image(const std::filesystem::path& path) {
  const std::string bytes = read_file(path.string());
  return decode_image({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()},
                      path.string());
}

void save_image(const std::filesystem::path& path, const cv::Mat& bgr, int jpeg_quality) {
  std::vector<unsigned char> encoded;
  std::vector<int> params;
  if (jpeg_like(path)) params = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
  bool ok = false;
  try {
    ok = cv::imencode(path.extension().string(), bgr, encoded, params);
  } catch (const cv::Exception& e) {
    throw OutputError("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw OutputError("cannot write " + path.string() + ": unsupported image format");
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace toile
