#pragma once
// Toile's values as Qt's: photo points and outlines (the work view's scene
// is in photo pixels) and file paths for display.

#include <filesystem>

#include <QPointF>
#include <QPolygonF>
#include <QString>
#include <opencv2/core.hpp>

#include "toile/mapping/region.hpp"

namespace toile::studio {

inline QPointF to_qpoint(cv::Point2f p) {
  return {p.x, p.y};
}

inline QPolygonF to_qpolygon(const Polygon& outline) {
  QPolygonF out;
  for (const cv::Point2f& p : outline) out << to_qpoint(p);
  return out;
}

/// A path as the user reads it (paths are UTF-8 on the platforms Toile runs on).
inline QString to_qstring(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

}  // namespace toile::studio
