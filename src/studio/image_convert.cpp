#include "studio/image_convert.hpp"

#include <algorithm>

#include <QBuffer>
#include <opencv2/imgproc.hpp>

#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile::studio {

QImage to_qimage(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  QImage out(bgr.cols, bgr.rows, QImage::Format_RGB888);
  for (int y = 0; y < bgr.rows; ++y) {
    cv::Mat row(1, bgr.cols, CV_8UC3, out.scanLine(y));
    cv::cvtColor(bgr.row(y), row, cv::COLOR_BGR2RGB);
  }
  return out;
}

std::vector<QImage> image_pyramid(const cv::Mat& bgr, int min_side) {
  std::vector<QImage> levels{to_qimage(bgr)};
  cv::Mat level = bgr;
  while (std::min(level.cols, level.rows) / 2 >= min_side) {
    cv::Mat half;
    cv::resize(level, half, cv::Size(level.cols / 2, level.rows / 2), 0, 0, cv::INTER_AREA);
    levels.push_back(to_qimage(half));
    level = half;
  }
  return levels;
}

QImage thumbnail(const cv::Mat& bgr, int side) {
  const double s = std::min(1.0, static_cast<double>(side) / std::max(bgr.cols, bgr.rows));
  cv::Mat small = bgr;
  if (s < 1.0) cv::resize(bgr, small, cv::Size(), s, s, cv::INTER_AREA);
  return to_qimage(small);
}

void save_png(const QImage& image, const std::filesystem::path& file) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) {
    throw OutputError("cannot write " + file.string() + ": the image cannot be encoded as PNG");
  }
  write_file_atomically(
      file, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace toile::studio
