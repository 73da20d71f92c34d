#include "toile/image/image_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <webp/decode.h>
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

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
std::uint16_t le16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

// A size read from a header, each side clamped to 2³⁰ (past every limit)
// so that it fits an int.
cv::Size clamped_size(std::int64_t width, std::int64_t height) {
  const auto side = [](std::int64_t v) {
    return static_cast<int>(std::clamp<std::int64_t>(v, 0, std::int64_t{1} << 30));
  };
  return {side(width), side(height)};
}

// BMP as OpenCV reads it (grfmt_bmp.cpp): an info header of 36 bytes or
// more holds 32-bit width and height (negative height: top-down), an OS/2
// core header of 12 bytes 16-bit ones; OpenCV refuses any other.
std::optional<cv::Size> sniff_bmp(std::span<const unsigned char> b) {
  if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return {};
  const std::uint32_t header = le32(&b[14]);
  if (header == 12) return clamped_size(le16(&b[18]), le16(&b[20]));
  if (header < 36) return {};
  const auto height = static_cast<std::int32_t>(le32(&b[22]));
  return clamped_size(static_cast<std::int32_t>(le32(&b[18])),
                      std::abs(static_cast<std::int64_t>(height)));
}

// Whether the bytes start as a WebP does: a RIFF container of form "WEBP".
bool riff_webp(std::span<const unsigned char> b) {
  return b.size() >= 12 && std::equal(b.begin(), b.begin() + 4, "RIFF") &&
         std::equal(b.begin() + 8, b.begin() + 12, "WEBP");
}

// WebP: the size libwebp reads from the first 32 bytes, as OpenCV's WebP
// decoder does both to claim the data and to size the image. A "WebP" that
// libwebp cannot read there must not reach cv::imdecode: OpenCV would try
// its later decoders, and GDCM reads any data with "DICM" at byte 128 (a
// 261-byte "WebP" took it over 2 GB; found by fuzzing).
std::optional<cv::Size> sniff_webp(std::span<const unsigned char> b) {
  constexpr std::size_t kHeaderSize = 32;  // OpenCV's WEBP_HEADER_SIZE
  if (b.size() < kHeaderSize || !riff_webp(b)) return {};
  WebPBitstreamFeatures features;
  if (WebPGetFeatures(b.data(), kHeaderSize, &features) != VP8_STATUS_OK) return {};
  return clamped_size(features.width, features.height);
}

// TIFF: ImageWidth (256) and ImageLength (257) of the first IFD, SHORT or
// LONG, in either byte order.
std::optional<cv::Size> sniff_tiff(std::span<const unsigned char> b) {
  if (b.size() < 8) return {};
  const bool little = b[0] == 'I' && b[1] == 'I';
  if (!little && !(b[0] == 'M' && b[1] == 'M')) return {};
  const auto u16 = [&](std::size_t at) { return little ? le16(&b[at]) : be16(&b[at]); };
  const auto u32 = [&](std::size_t at) { return little ? le32(&b[at]) : be32(&b[at]); };
  if (u16(2) != 42) return {};
  const std::uint64_t ifd = u32(4);
  if (ifd + 2 > b.size()) return {};
  const std::uint64_t entries = u16(ifd);
  std::optional<std::int64_t> width, height;
  for (std::uint64_t k = 0; k < entries; ++k) {
    const std::uint64_t at = ifd + 2 + 12 * k;
    if (at + 12 > b.size()) break;
    const std::uint16_t tag = u16(at), type = u16(at + 2);
    if (tag != 256 && tag != 257) continue;
    std::optional<std::int64_t> value;
    if (type == 3) value = u16(at + 8);  // SHORT
    if (type == 4) value = u32(at + 8);  // LONG
    (tag == 256 ? width : height) = value;
  }
  if (!width || !height) return {};
  return clamped_size(*width, *height);
}

}  // namespace

std::optional<cv::Size> sniff_image_size(std::span<const unsigned char> bytes) {
  for (const auto sniff : {sniff_png, sniff_jpeg, sniff_bmp, sniff_webp, sniff_tiff}) {
    if (auto size = sniff(bytes)) return size;
  }
  return {};
}

namespace {

// No log lines of OpenCV's own on stderr. (Its pixel limit cannot be set
// from here: OpenCV reads OPENCV_IO_MAX_IMAGE_PIXELS when it is loaded, and
// its default, 2³⁰ pixels, let a 52-byte BMP claiming 141312 × 6144 pixels
// allocate 2.6 GB (found by fuzzing). Every format that reaches OpenCV has
// its header read here first: sniff_image_size.)
void configure_decoders() {
  static const bool configured = [] {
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
         riff_webp(b);
}

}  // namespace

cv::Mat decode_image(std::span<const unsigned char> bytes, const std::string& name) {
  configure_decoders();
  if (bytes.empty()) throw InputError(name + ": empty file, expected an image");
  if (!has_supported_signature(bytes)) {
    throw InputError(name + ": not a readable image (not PNG, JPEG, TIFF, BMP or WebP)");
  }
  const auto size = sniff_image_size(bytes);
  // A WebP whose header libwebp cannot read (see sniff_webp; a 432-byte one
  // whose first chunk was not VP8, VP8L or VP8X took OpenCV 10 s and
  // gigabytes, found by fuzzing).
  if (!size && riff_webp(bytes)) {
    throw InputError(name + ": not a readable WebP (libwebp cannot read its header)");
  }
  if (size) {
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

std::string image_format_of(const std::filesystem::path& path, std::string_view format) {
  std::string f(format.empty() ? path.extension().string() : std::string(format));
  if (f.starts_with('.')) f.erase(0, 1);
  std::transform(f.begin(), f.end(), f.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (f.empty()) return "png";
  if (f == "jpeg") return "jpg";
  if (f == "tiff") return "tif";
  for (const char* known : {"png", "jpg", "bmp", "tif", "webp"}) {
    if (f == known) return f;
  }
  throw OutputError("cannot write " + path.string() + ": unknown image format '" + f +
                    "' (use png, jpg, tif, bmp or webp)");
}

void save_image(const std::filesystem::path& path, const cv::Mat& bgr, int jpeg_quality,
                std::string_view format) {
  const std::string f = image_format_of(path, format);
  std::vector<unsigned char> encoded;
  std::vector<int> params;
  if (f == "jpg") params = {cv::IMWRITE_JPEG_QUALITY, jpeg_quality};
  bool ok = false;
  try {
    ok = cv::imencode("." + f, bgr, encoded, params);
  } catch (const cv::Exception& e) {
    throw OutputError("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw OutputError("cannot write " + path.string() + ": cannot encode as " + f);
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace toile
