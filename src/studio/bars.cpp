#include "studio/bars.hpp"

#include <functional>

#include <QColorDialog>
#include <QDragEnterEvent>
#include <QGridLayout>
#include <QListWidget>
#include <QMimeData>
#include <QPainter>
#include <QPainterPath>
#include <QToolButton>
#include <QVBoxLayout>

#include "studio/qt_types.hpp"
#include "toile/error.hpp"

namespace toile::studio {
namespace {

// A thumbnail list that accepts image files dropped on it.
class DropList : public QListWidget {
 public:
  std::function<void(const QStringList&)> on_drop;

 protected:
  void dragEnterEvent(QDragEnterEvent* e) override {
    if (on_drop && e->mimeData()->hasUrls()) e->acceptProposedAction();
  }
  void dragMoveEvent(QDragMoveEvent* e) override {
    if (on_drop && e->mimeData()->hasUrls()) e->acceptProposedAction();
  }
  void dropEvent(QDropEvent* e) override {
    QStringList files;
    for (const QUrl& url : e->mimeData()->urls()) {
      if (url.isLocalFile()) files << url.toLocalFile();
    }
    if (!files.isEmpty()) on_drop(files);
    e->acceptProposedAction();
  }
};

QListWidget* thumbnail_list(QListWidget* list, QListView::Flow flow, int side) {
  list->setViewMode(QListView::IconMode);
  list->setFlow(flow);
  list->setWrapping(flow == QListView::LeftToRight ? false : true);
  list->setResizeMode(QListView::Adjust);
  list->setMovement(QListView::Static);
  list->setIconSize(QSize(side, side));
  list->setSpacing(4);
  list->setUniformItemSizes(true);
  list->setSelectionMode(QAbstractItemView::SingleSelection);
  return list;
}

// A rounded square icon of an image, cropped to a square.
QIcon rounded(const QImage& image, int side) {
  QPixmap pm(side, side);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  QPainterPath clip;
  clip.addRoundedRect(QRectF(0, 0, side, side), 6, 6);
  p.setClipPath(clip);
  const QImage scaled =
      image.scaled(side, side, Qt::KeepAspectRatioByExpanding, Qt::SmoothTransformation);
  p.drawImage(QPointF((side - scaled.width()) / 2.0, (side - scaled.height()) / 2.0), scaled);
  return QIcon(pm);
}

}  // namespace

StyleBar::StyleBar(AssetLibrary* library, QWidget* parent) : QWidget(parent), library_(library) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  list_ = thumbnail_list(new QListWidget, QListView::LeftToRight, 96);
  list_->setFlow(QListView::TopToBottom);
  list_->setWrapping(false);
  list_->setObjectName("style-bar");
  list_->setToolTip(
      tr("Model photos of the %1; click one to open its document").arg(library_->description()));
  layout->addWidget(list_);
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const int i = list_->row(item);
    if (i >= 0 && i < static_cast<int>(photos_.size()))
      emit photo_opened(photos_[static_cast<std::size_t>(i)]);
  });
  reload();
}

void StyleBar::reload() {
  photos_ = library_->photos();
  list_->clear();
  for (const PhotoAsset& p : photos_) {
    auto* item = new QListWidgetItem(rounded(p.thumbnail, 96), QString::fromStdString(p.name));
    item->setToolTip(to_qstring(p.file));
    list_->addItem(item);
  }
}

FabricBar::FabricBar(AssetLibrary* library, QWidget* parent) : QWidget(parent), library_(library) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* list = new DropList;
  list->on_drop = [this](const QStringList& files) { add_files(files); };
  list->setAcceptDrops(true);
  list->setDragDropMode(QAbstractItemView::DropOnly);
  list_ = thumbnail_list(list, QListView::LeftToRight, 72);
  list_->setObjectName("fabric-bar");
  list_->setToolTip(tr("Fabrics of the %1: click one to map it into the selected region; drop "
                       "image files here to add them")
                        .arg(library_->description()));
  layout->addWidget(list_);
  connect(list_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { pick(list_->row(item)); });
  reload();
}

void FabricBar::reload() {
  fabrics_ = library_->fabrics();
  list_->clear();
  for (const FabricAsset& f : fabrics_) {
    auto* item = new QListWidgetItem(rounded(f.thumbnail, 72), QString::fromStdString(f.name));
    item->setToolTip(QString::fromStdString(
        f.ref.procedural.empty() ? f.ref.href : "procedural: " + f.ref.procedural));
    list_->addItem(item);
  }
}

void FabricBar::pick(int index) {
  if (index < 0 || index >= static_cast<int>(fabrics_.size())) return;
  list_->setCurrentRow(index);
  emit fabric_picked(fabrics_[static_cast<std::size_t>(index)]);
}

void FabricBar::add_files(const QStringList& files) {
  bool added = false;
  for (const QString& f : files) {
    try {
      library_->add_fabric(f.toStdString());
      added = true;
    } catch (const std::exception& e) {
      emit error(QString::fromUtf8(e.what()));
    }
  }
  if (added) {
    reload();
    list_->setCurrentRow(list_->count() - 1);
    list_->scrollToBottom();
  }
}

ColorBar::ColorBar(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(6, 6, 6, 6);
  grid->setSpacing(4);
  // Colourways a designer reaches for first: neutrals, then the season's hues.
  const char* swatches[] = {"#f4f1ea", "#d9cbb3", "#8c7b6b", "#3b3b3b", "#141414", "#1d3557",
                            "#457b9d", "#a8dadc", "#2a9d8f", "#3a5a40", "#e9c46a", "#f4a261",
                            "#e76f51", "#9b2226", "#c9184a", "#6a4c93"};
  int i = 0;
  for (const char* hex : swatches) {
    auto* b = new QToolButton;
    const QColor c(hex);
    b->setFixedSize(26, 26);
    b->setToolTip(c.name());
    b->setStyleSheet(
        QString("QToolButton { background: %1; border: 1px solid #1c1c1e; border-radius: 4px; }"
                "QToolButton:hover { border: 2px solid #ffffff; }")
            .arg(c.name()));
    connect(b, &QToolButton::clicked, this, [this, c] { emit color_picked(c); });
    grid->addWidget(b, i / 8, i % 8);
    ++i;
  }
  auto* custom = new QToolButton;
  custom->setText(tr("Custom…"));
  custom->setToolTip(tr("Pick any colour"));
  connect(custom, &QToolButton::clicked, this, [this] {
    const QColor c = QColorDialog::getColor(Qt::white, this, tr("Region colour"));
    if (c.isValid()) emit color_picked(c);
  });
  grid->addWidget(custom, 2, 0, 1, 8);
  grid->setRowStretch(3, 1);
}

}  // namespace toile::studio
