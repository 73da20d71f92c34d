#pragma once
// From OpenCV's 8-bit BGR matrices (the core) to Qt's images (the views),
// and Qt's images saved the way every file of the program is.

#include <filesystem>
#include <vector>

#include <QImage>
#include <opencv2/core.hpp>

namespace toile::studio {

/// A deep copy of an 8-bit BGR matrix as a QImage (RGB888).
QImage to_qimage(const cv::Mat& bgr);

/// An image and its halvings down to `min_side`, for drawing a large image
/// at any zoom without rescaling all of it on every paint.
std::vector<QImage> image_pyramid(const cv::Mat& bgr, int min_side = 256);

/// A thumbnail of at most `side` pixels a side.
QImage thumbnail(const cv::Mat& bgr, int side);

/// Writes `image` as PNG through write_file_atomically (so a device, FIFO
/// or link is treated as every save treats it); throws OutputError.
void save_png(const QImage& image, const std::filesystem::path& file);

}  // namespace toile::studio
