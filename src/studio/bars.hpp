#pragma once
// The Style, Fabric and Color bars (docs/paper.md §2): thumbnails of the model
// photos and fabrics of the library, and colour swatches. Opening a photo
// starts or reopens its document; clicking a fabric or a colour maps it into
// the selected region at once.

#include <vector>

#include <QColor>
#include <QWidget>

#include "studio/asset_library.hpp"

class QListWidget;

namespace toile::studio {

class StyleBar : public QWidget {
  Q_OBJECT

 public:
  StyleBar(AssetLibrary* library, QWidget* parent = nullptr);
  void reload();
  const std::vector<PhotoAsset>& photos() const { return photos_; }

 signals:
  void photo_opened(const toile::studio::PhotoAsset& photo);

 private:
  AssetLibrary* library_;
  QListWidget* list_;
  std::vector<PhotoAsset> photos_;
};

class FabricBar : public QWidget {
  Q_OBJECT

 public:
  FabricBar(AssetLibrary* library, QWidget* parent = nullptr);
  void reload();
  const std::vector<FabricAsset>& fabrics() const { return fabrics_; }
  /// Adds image files to the library (what a drop does); reports errors.
  void add_files(const QStringList& files);
  /// Picks the fabric at `index` (what a click does).
  void pick(int index);

 signals:
  void fabric_picked(const toile::studio::FabricAsset& fabric);
  void error(const QString& text);

 private:
  AssetLibrary* library_;
  QListWidget* list_;
  std::vector<FabricAsset> fabrics_;
};

class ColorBar : public QWidget {
  Q_OBJECT

 public:
  explicit ColorBar(QWidget* parent = nullptr);

 signals:
  void color_picked(const QColor& color);
};

}  // namespace toile::studio
