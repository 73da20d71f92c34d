#pragma once
// The control box (docs/paper.md §2: "a control box for the mapping"): the
// regions, and the selected region's fabric placement, shading, feather and
// mesh. Every change is an undo step; a slider dragged through many values
// merges into one.

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QGroupBox;

namespace toile::studio {

class StudioDocument;

class ControlBox : public QWidget {
  Q_OBJECT

 public:
  ControlBox(StudioDocument* doc, QWidget* parent = nullptr);

  /// Rows and columns the next generated mesh gets.
  void set_mesh_size(int rows, int cols);
  /// Generates the selected region's mesh with the rows and columns shown.
  void generate_mesh();
  void reset_mesh();

 signals:
  /// The soft falloff radius of mesh drags, photo pixels (0: off).
  void falloff_changed(float px);

 private:
  QGroupBox* build_regions_group();
  QGroupBox* build_placement_group();
  QGroupBox* build_shading_group();
  QGroupBox* build_mesh_group();
  void connect_edits();
  void refresh();
  void refresh_regions();
  // Editors with a value that a slider and a spin box show together.
  QDoubleSpinBox* slider_pair(QSlider*& slider, double lo, double hi, double step, int decimals);

  StudioDocument* doc_;
  bool refreshing_ = false;
  QListWidget* regions_;
  QLineEdit* name_;
  QPushButton* delete_region_;
  QGroupBox *placement_box_, *shading_box_, *mesh_box_;
  QDoubleSpinBox *scale_, *rotation_, *offset_x_, *offset_y_;
  QComboBox* mode_;
  QSlider *strength_slider_, *gloss_slider_;
  QDoubleSpinBox *strength_, *gloss_, *feather_;
  QSpinBox *rows_, *cols_;
  QComboBox* method_;
  QDoubleSpinBox* falloff_;
  QPushButton *generate_, *reset_;
};

}  // namespace toile::studio
