#pragma once
// The fabric image window (docs/paper.md §2): the selected region's fabric as
// it lies on the undeformed source plane (placement applied, tiled), with
// the source mesh over it, so the designer sees which part of the fabric
// each mesh cell carries.

#include <QImage>
#include <QWidget>

#include "toile/mapping/document.hpp"
#include "toile/mapping/fabric.hpp"

namespace toile::studio {

class StudioDocument;

/// The fabric of `region` on its source plane: the source mesh's bounds at
/// `px_per_photo_px` image pixels per photo pixel, each pixel the fabric
/// texel its source-plane point shows (the placement of mapping-xml.md,
/// nearest texel, tiled). A colour region gives a flat image of its colour.
cv::Mat source_plane_image(const RegionSpec& region, const FabricImage* fabric,
                           double px_per_photo_px);

class FabricWindow : public QWidget {
  Q_OBJECT

 public:
  FabricWindow(StudioDocument* doc, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {280, 300}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void rebuild();

  StudioDocument* doc_;
  QImage image_;
  double scale_ = 1.0;  // image pixels per photo pixel
  QString caption_;
};

}  // namespace toile::studio
