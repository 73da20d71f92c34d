#pragma once
// The 3D fitting workspace (the paper's second screen, issue 7): a body
// (a built-in avatar of a chosen size, or an imported body file) and a
// garment (a built-in sample drafted to the body, a pattern file, or the
// pattern workspace's pieces), a fabric preset, and Simulate: sewing and
// draping run off the GUI thread while the view shows the cloth of the
// latest step, with Pause / Resume / Stop / Reset. At rest the garment can
// be shown as a fit map and exported as glTF, OBJ or PNG views.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <QTimer>
#include <QWidget>
#include <opencv2/core.hpp>

#include "studio/drape_runner.hpp"
#include "studio/piece_fabrics.hpp"
#include "toile/drape/body.hpp"
#include "toile/drape/drape.hpp"
#include "toile/pattern/garment.hpp"

class QCheckBox;
class QFormLayout;
class QGroupBox;
class QToolBar;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QAction;

namespace toile::studio {

class FittingView;

class FittingWorkspace : public QWidget {
  Q_OBJECT

 public:
  explicit FittingWorkspace(QWidget* parent = nullptr);
  ~FittingWorkspace() override;

  FittingView* view() { return view_; }
  /// The verdict row as shown ("OK", or "Failed: …"), for tests.
  QString verdict_text() const;
  DrapeRunner* runner() { return &runner_; }

  /// The built-in avatar of that size (avatar_sizes()), made off the GUI thread.
  void set_avatar(const std::string& size);
  /// A body file (load_body), read off the GUI thread; errors are shown.
  void load_body_file(const std::filesystem::path& file);
  /// A built-in sample (sample_garment_names()), drafted to the body.
  void set_sample(const std::string& name);
  /// A garment of a pattern file or of the pattern workspace, with the
  /// fabric images its pieces wear in the view (photo pieces) and the
  /// fabric preset of each piece that has its own.
  void set_garment(const Garment& garment, const QString& label, PieceTextures textures = {},
                   PieceFabrics fabrics = {});
  /// The first garment of a pattern file (load_pattern_file), or a sample's name.
  void open_garment(const std::string& file_or_sample);
  /// The garment's fabric: what every piece without one of its own wears.
  void set_fabric(const std::string& preset);
  /// A piece's own fabric preset (empty: the garment's again). Shown at
  /// once: the piece wears the preset's swatch; the next simulation drapes
  /// the piece in the preset's physics.
  void set_piece_fabric(const std::string& piece, const std::string& preset);
  const PieceFabrics& piece_fabrics() const { return piece_fabrics_; }
  /// Whether the garment is the pattern workspace's (Drape), which then
  /// keeps the pieces' fabrics chosen here; set_garment, set_sample and
  /// open_garment clear it.
  void mark_from_pattern() { from_pattern_ = true; }
  bool garment_from_pattern() const { return from_pattern_; }

  /// Starts draping (once the body is ready: it waits for one being made).
  void simulate();
  void set_paused(bool paused);
  void stop();
  /// Shows the garment as it starts, arranged around the body.
  void reset();
  void set_fit_map(bool on);

  bool busy() const { return body_jobs_ > 0 || runner_.running(); }
  const std::optional<DrapeResult>& result() const { return result_; }
  const std::optional<DrapeBody>& body() const { return body_; }

  /// glTF binary or OBJ of the dressed body; PNGs of the five views into a folder.
  void export_glb(const std::filesystem::path& file);
  void export_obj(const std::filesystem::path& file);
  void export_views(const std::filesystem::path& dir);

 signals:
  /// The garment shown is final: arranged (after a reset) or draped.
  void shown(bool draped);
  /// A line for the status bar (progress, seam gap).
  void status(const QString& text);
  void error(const QString& title, const QString& text);
  /// A piece's fabric was chosen here (the pattern keeps it).
  void piece_fabrics_changed(const toile::studio::PieceFabrics& fabrics);

 private:
  static constexpr const char* kDefaultSample = "sleeveless_dress";

  void build_ui();
  QGroupBox* build_body_group();
  QGroupBox* build_garment_group();
  void add_piece_fabric_rows(QFormLayout* garment_form);
  QGroupBox* build_simulation_group();
  QGroupBox* build_display_group();
  QGroupBox* build_export_group();
  QToolBar* build_view_and_bar();
  // Makes a body off the GUI thread: body_ready() takes it, or its error is
  // shown under `error_title`.
  void make_body(std::function<DrapeBody()> make, const QString& error_title);
  void body_ready(DrapeBody body);
  void start_run(DrapeStage stage);
  void on_finished(const DrapeOutcome& outcome);
  void on_tick();
  void show_result();
  void show_verdict(const DrapeReport& report);
  void update_buttons();
  bool need_result(const QString& what);
  void export_mesh(const std::filesystem::path& file, const QString& what,
                   void (*write)(const std::filesystem::path&, const DrapeBody&,
                                 const std::vector<const ClothModel*>&));

  FittingView* view_ = nullptr;
  void refresh_pieces();

  QComboBox *avatar_box_ = nullptr, *garment_box_ = nullptr, *fabric_box_ = nullptr,
            *piece_box_ = nullptr, *piece_fabric_box_ = nullptr;
  QLabel *body_label_ = nullptr, *phase_label_ = nullptr, *gap_label_ = nullptr,
         *verdict_label_ = nullptr, *report_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton *simulate_ = nullptr, *pause_ = nullptr, *stop_ = nullptr, *reset_ = nullptr;
  QCheckBox* fit_map_box_ = nullptr;
  QAction* fit_map_action_ = nullptr;

  DrapeRunner runner_;
  QTimer frame_timer_;  // takes the runner's latest frame to the view
  std::optional<DrapeBody> body_;
  int body_jobs_ = 0;
  Garment garment_;
  std::string sample_;      // non-empty: garment_ is this sample drafted to the body
  PieceTextures textures_;  // by piece name
  PieceFabrics piece_fabrics_;
  bool from_pattern_ = false;
  std::string fabric_ = "cotton_shirting";
  std::optional<DrapeResult> result_;
  NamedMesh result_mesh_;  // the result's garment, its particles and their strain
  std::vector<int> particle_of_vertex_;
  std::vector<double> strain_;
  DrapeStage running_stage_ = DrapeStage::kArranged;
  bool simulate_pending_ = false, fit_map_ = false;
};

}  // namespace toile::studio
