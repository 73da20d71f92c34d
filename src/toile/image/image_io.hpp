#pragma once
// Reading and writing raster images (photos, fabrics, results) with the checks
// a user's files need: size limits read from the header before decoding,
// clear errors naming the file, and atomic saves.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace toile {

/// Largest image accepted, in pixels (a 100-megapixel medium-format photo fits;
/// a header claiming 30000 × 30000 does not).
inline constexpr std::int64_t kMaxImagePixels = 120'000'000;
/// Largest side accepted, in pixels.
inline constexpr int kMaxImageSide = 30'000;

/// Width and height declared by a PNG, JPEG, BMP, WebP or TIFF header, read
/// without decoding (each side clamped to 2³⁰). Returns nothing for other
/// formats or unrecognised data.
std::optional<cv::Size> sniff_image_size(std::span<const unsigned char> bytes);

/// Decodes an encoded image (PNG, JPEG, BMP, TIFF, WebP… as OpenCV supports)
/// into 8-bit BGR. `name` is used in messages. Throws InputError for empty,
/// truncated, oversized or undecodable data.
cv::Mat decode_image(std::span<const unsigned char> bytes, const std::string& name);

/// Reads an image file into 8-bit BGR; throws InputError naming the file.
cv::Mat load_image(const std::filesystem::path& path);

/// The image format to write `path` in: `format` when given, else the
/// path's extension, else PNG; one of "png", "jpg", "bmp", "tif", "webp"
/// (".jpeg" and ".tiff" spelled as those). Throws OutputError for another.
std::string image_format_of(const std::filesystem::path& path, std::string_view format = {});

/// Writes an 8-bit BGR image through write_file_atomically, in the format
/// image_format_of gives. Throws OutputError.
void save_image(const std::filesystem::path& path, const cv::Mat& bgr, int jpeg_quality = 95,
                std::string_view format = {});

}  // namespace toile
