#include "studio/fitting_workspace.hpp"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QFutureWatcher>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>

#include "studio/fitting_view.hpp"
#include "studio/image_convert.hpp"
#include "studio/qt_types.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/error.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

// The body as the view draws it: a little glossier than the renderer's
// default, as skin.
render::SceneMesh body_scene_mesh(const DrapeBody& body) {
  render::SceneMesh out = scene_mesh(body_mesh(body));
  out.shininess = 40.0f;
  out.specular = 0.15f;
  return out;
}

QString phase_text(const std::string& phase) {
  return phase == "sewing" ? QObject::tr("Sewing") : QObject::tr("Settling");
}

}  // namespace

FittingWorkspace::FittingWorkspace(QWidget* parent) : QWidget(parent) {
  build_ui();
  connect(&runner_, &DrapeRunner::finished, this, &FittingWorkspace::on_finished);
  // About 30 frames a second: as fast as a person follows the cloth, and
  // the GUI thread keeps most of its time for the user.
  frame_timer_.setInterval(33);
  connect(&frame_timer_, &QTimer::timeout, this, &FittingWorkspace::on_tick);
  garment_ = make_sample_garment(kDefaultSample);
  sample_ = kDefaultSample;
  update_buttons();
}

FittingWorkspace::~FittingWorkspace() {
  runner_.stop();
  runner_.wait();
}

void FittingWorkspace::update_buttons() {
  const bool running = runner_.running();
  const bool ready = body_.has_value() && body_jobs_ == 0;
  simulate_->setEnabled(ready && !running);
  pause_->setEnabled(running && running_stage_ == DrapeStage::kDraped);
  stop_->setEnabled(running && running_stage_ == DrapeStage::kDraped);
  reset_->setEnabled(ready && !running);
  for (QComboBox* b : {avatar_box_, garment_box_, fabric_box_, piece_box_, piece_fabric_box_})
    b->setEnabled(!running);
  if (!running && pause_->isChecked()) {
    const QSignalBlocker block(pause_);
    pause_->setChecked(false);
    pause_->setText(tr("Pause"));
  }
}

// ---- body and garment ------------------------------------------------------

void FittingWorkspace::set_avatar(const std::string& size) {
  body_label_->setText(tr("Making the avatar…"));
  make_body([size] { return avatar_body(size); }, tr("Avatar"));
}

void FittingWorkspace::load_body_file(const fs::path& file) {
  body_label_->setText(tr("Reading %1…").arg(to_qstring(file.filename())));
  make_body([file] { return load_body(file); }, tr("Import body"));
}

void FittingWorkspace::make_body(std::function<DrapeBody()> make, const QString& error_title) {
  ++body_jobs_;
  update_buttons();
  auto* watcher = new QFutureWatcher<std::pair<std::optional<DrapeBody>, QString>>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, error_title] {
    auto [body, err] = watcher->result();
    watcher->deleteLater();
    --body_jobs_;
    if (body) {
      body_ready(std::move(*body));
      return;
    }
    body_label_->setText(body_ ? QString::fromStdString(body_->source) : QString());
    update_buttons();
    emit error(error_title, err);
  });
  watcher->setFuture(QtConcurrent::run([make = std::move(make)] {
    try {
      return std::pair<std::optional<DrapeBody>, QString>(make(), {});
    } catch (const std::exception& e) {
      return std::pair<std::optional<DrapeBody>, QString>(std::nullopt, e.what());
    }
  }));
}

void FittingWorkspace::body_ready(DrapeBody body) {
  body_ = std::move(body);
  QString text = QString::fromStdString(body_->source) +
                 tr(" · %1 triangles").arg(body_->mesh.triangle_count());
  for (const std::string& w : body_->warnings) text += "\n" + QString::fromStdString(w);
  body_label_->setText(text);
  view_->set_body(body_scene_mesh(*body_));
  if (!sample_.empty()) {
    try {
      garment_ = make_sample_garment(sample_, body_measurements(*body_));
    } catch (const InputError& e) {
      emit error(tr("Draft the sample"), QString::fromUtf8(e.what()));
    }
  }
  update_buttons();
  if (simulate_pending_) {
    simulate_pending_ = false;
    simulate();
  } else {
    reset();
  }
}

void FittingWorkspace::set_sample(const std::string& name) {
  try {
    garment_ =
        body_ ? make_sample_garment(name, body_measurements(*body_)) : make_sample_garment(name);
  } catch (const InputError& e) {
    emit error(tr("Sample garment"), QString::fromUtf8(e.what()));
    return;
  }
  sample_ = name;
  from_pattern_ = false;
  textures_.clear();
  piece_fabrics_.clear();
  const int i = garment_box_->findData(QString::fromStdString(name));
  if (i >= 0) garment_box_->setCurrentIndex(i);
  reset();
}

void FittingWorkspace::set_garment(const Garment& garment, const QString& label,
                                   PieceTextures textures, PieceFabrics fabrics) {
  garment_ = garment;
  sample_.clear();
  from_pattern_ = false;
  textures_ = std::move(textures);
  piece_fabrics_ = std::move(fabrics);
  int i = garment_box_->findData(QString());
  if (i < 0) {
    garment_box_->addItem(label, QString());
    i = garment_box_->count() - 1;
  }
  garment_box_->setItemText(i, label);
  garment_box_->setCurrentIndex(i);
  if (!garment.fabric.empty()) {
    for (const FabricProperties& f : fabric_presets())
      if (f.name == garment.fabric) set_fabric(f.name);
  }
  reset();
}

void FittingWorkspace::open_garment(const std::string& file_or_sample) {
  for (const std::string& n : sample_garment_names()) {
    if (n == file_or_sample) return set_sample(n);
  }
  try {
    PatternFile file = load_pattern_file(file_or_sample);
    file.keep_size({}, file_or_sample);  // a graded pattern's sample size
    const Garment& g = file.pattern.garments.at(0);
    set_garment(g, QString::fromStdString(g.name.empty() ? fs::path(file_or_sample).stem().string()
                                                         : g.name));
  } catch (const std::exception& e) {
    emit error(tr("Open pattern"), QString::fromUtf8(e.what()));
  }
}

void FittingWorkspace::set_fabric(const std::string& preset) {
  fabric_ = preset;
  fabric_box_->setCurrentText(QString::fromStdString(preset));
  refresh_pieces();
}

void FittingWorkspace::set_piece_fabric(const std::string& piece, const std::string& preset) {
  if (!garment_.find_piece(piece)) return;
  if (preset.empty()) {
    piece_fabrics_.erase(piece);
  } else {
    try {
      fabric_preset(preset);
    } catch (const InputError& e) {
      emit error(tr("Fabric"), QString::fromUtf8(e.what()));
      return;
    }
    piece_fabrics_[piece] = preset;
  }
  refresh_pieces();
  if (!runner_.running()) show_result();
  emit piece_fabrics_changed(piece_fabrics_);
}

void FittingWorkspace::refresh_pieces() {
  const QString current = piece_box_->currentText();
  {
    const QSignalBlocker block(piece_box_);
    piece_box_->clear();
    for (const Piece& p : garment_.pieces) piece_box_->addItem(QString::fromStdString(p.name));
    piece_box_->setCurrentIndex(std::max(0, piece_box_->findText(current)));
  }
  emit piece_box_->currentIndexChanged(piece_box_->currentIndex());
}

// ---- simulation ------------------------------------------------------------

void FittingWorkspace::simulate() {
  if (runner_.running()) return;
  if (!body_ || body_jobs_ > 0) {
    simulate_pending_ = true;  // once the body is ready
    return;
  }
  start_run(DrapeStage::kDraped);
}

void FittingWorkspace::reset() {
  refresh_pieces();
  if (!body_ || body_jobs_ > 0 || runner_.running()) return;
  start_run(DrapeStage::kArranged);
}

void FittingWorkspace::start_run(DrapeStage stage) {
  DrapeSettings settings;
  try {
    settings.fabric = fabric_preset(fabric_);
    settings.piece_fabrics = piece_physics(garment_, piece_fabrics_);
  } catch (const InputError& e) {
    emit error(tr("Fabric"), QString::fromUtf8(e.what()));
    return;
  }
  settings.stop_after = stage;
  running_stage_ = stage;
  result_.reset();
  report_label_->clear();
  if (stage == DrapeStage::kDraped) {
    progress_->setRange(0, 0);
    phase_label_->setText(tr("Starting…"));
    frame_timer_.start();
    view_->set_live(true);
  }
  runner_.start(garment_, *body_, settings);
  update_buttons();
}

void FittingWorkspace::set_paused(bool paused) {
  runner_.set_paused(paused);
  pause_->setText(paused ? tr("Resume") : tr("Pause"));
  if (paused) emit status(tr("Paused"));
}

void FittingWorkspace::stop() {
  runner_.stop();
}

void FittingWorkspace::on_tick() {
  std::optional<DrapeFrame> f = runner_.take_frame();
  if (!f) return;
  view_->show_frame(
      GarmentFrame{std::move(f->positions), std::move(f->normals), std::move(f->triangles)});
  phase_label_->setText(QString("%1 · step %2").arg(phase_text(f->phase)).arg(f->step));
  gap_label_->setText(f->phase == "sewing" ? QString("%1 mm").arg(1e3 * f->seam_gap, 0, 'f', 1)
                                           : tr("sewn"));
  if (f->phase == "settling") {
    // Settling ends at rest or at the cap, whichever first.
    const int cap = DrapeSettings().max_settle_steps;
    progress_->setRange(0, cap);
    progress_->setValue(std::min(cap, f->step));
    progress_->setFormat(tr("Settling %p%"));
  } else {
    progress_->setRange(0, 0);
  }
  emit status(QString("%1 — step %2 · seam gap %3 mm · fastest particle %4 m/s")
                  .arg(phase_text(f->phase))
                  .arg(f->step)
                  .arg(1e3 * f->seam_gap, 0, 'f', 1)
                  .arg(f->max_speed, 0, 'f', 3));
}

void FittingWorkspace::on_finished(const DrapeOutcome& outcome) {
  frame_timer_.stop();
  view_->set_live(false);
  progress_->setRange(0, 1);
  progress_->setValue(outcome.result && running_stage_ == DrapeStage::kDraped ? 1 : 0);
  progress_->setFormat(outcome.result && outcome.result->report.cancelled ? tr("Stopped")
                                                                          : tr("Done"));
  if (!outcome.result) {
    update_buttons();
    phase_label_->setText("—");
    emit error(tr("Simulate"), outcome.error);
    return;
  }
  result_ = outcome.result;
  result_mesh_ = outcome.garment;
  particle_of_vertex_ = outcome.particle_of_vertex;
  strain_ = outcome.strain;
  const DrapeReport& r = result_->report;
  const bool draped = running_stage_ == DrapeStage::kDraped;
  if (draped) {
    phase_label_->setText(r.cancelled ? tr("Stopped") : r.at_rest ? tr("At rest") : tr("Capped"));
    gap_label_->setText(QString("%1 mm").arg(r.seam_gap_max_mm, 0, 'f', 1));
    report_label_->setText(tr("%1 particles · %2 s (sewing %3 s, settling %4 s)\n"
                              "strain p99 %5% · %6 particles inside the body")
                               .arg(r.particles)
                               .arg(r.seconds_total, 0, 'f', 2)
                               .arg(r.seconds_sewing, 0, 'f', 2)
                               .arg(r.seconds_settle, 0, 'f', 2)
                               .arg(100 * r.strain_p99, 0, 'f', 1)
                               .arg(r.penetrating_particles));
    show_verdict(r);
    emit status(tr("Draped in %1 s: %2 · verdict %3")
                    .arg(r.seconds_total, 0, 'f', 2)
                    .arg(r.cancelled ? tr("stopped")
                         : r.at_rest ? tr("at rest")
                                     : tr("not at rest"))
                    .arg(r.verdict && r.verdict->ok ? tr("ok") : tr("failed")));
  } else {
    phase_label_->setText(tr("Arranged"));
    gap_label_->setText("—");
    verdict_label_->setText("—");
    emit status(
        tr("Arranged %1 pieces around the body: press Simulate").arg(garment_.pieces.size()));
  }
  show_result();
  update_buttons();
  emit shown(draped);
}

// The same verdict as `toile drape` gives: ok, or failed with its reasons.
void FittingWorkspace::show_verdict(const DrapeReport& r) {
  if (!r.verdict) {
    verdict_label_->setText("—");
    return;
  }
  if (r.verdict->ok) {
    verdict_label_->setText(tr("OK"));
    verdict_label_->setStyleSheet("color: #5fbf6f;");
    return;
  }
  QStringList reasons;
  for (const std::string& why : r.verdict->reasons) reasons << QString::fromStdString(why);
  verdict_label_->setText(tr("Failed: %1").arg(reasons.join("; ")));
  verdict_label_->setStyleSheet("color: #e0605a;");
}

QString FittingWorkspace::verdict_text() const {
  return verdict_label_->text();
}

void FittingWorkspace::show_result() {
  if (!result_) return;
  const NamedMesh& named = result_mesh_;
  render::SceneMesh whole = scene_mesh(named);
  const bool fit_map = fit_map_ && running_stage_ == DrapeStage::kDraped;
  if (fit_map) paint_fit_map(whole, strain_, particle_of_vertex_);
  // One mesh per piece, each wearing its own fabric: a photo piece its
  // region's image, a piece with a fabric of its own that preset's swatch,
  // any other the garment's shaded colour (or all the fit map).
  const ClothModel& cloth = result_->cloth;
  std::vector<int> piece_of_vertex(particle_of_vertex_.size(), 0);
  for (std::size_t v = 0; v < particle_of_vertex_.size(); ++v)
    piece_of_vertex[v] = cloth.piece.at(static_cast<std::size_t>(particle_of_vertex_[v]));
  const int pieces = std::max(1, static_cast<int>(garment_.pieces.size()));
  std::vector<std::vector<Eigen::Vector2d>> uvs;
  std::vector<render::SceneMesh> meshes =
      split_by_piece(whole, piece_of_vertex, pieces, named.mesh.uvs, &uvs);
  std::vector<render::SceneMesh> shown;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    if (meshes[i].indices.empty()) continue;
    if (!fit_map && i < garment_.pieces.size()) {
      const std::string& name = garment_.pieces[i].name;
      if (const auto f = piece_fabrics_.find(name); f != piece_fabrics_.end()) {
        apply_texture(meshes[i], preset_swatch(f->second), uvs[i]);
      } else if (const auto t = textures_.find(name); t != textures_.end()) {
        apply_texture(meshes[i], t->second, uvs[i]);
      }
    }
    shown.push_back(std::move(meshes[i]));
  }
  view_->set_garment(std::move(shown));
  view_->set_legend_visible(fit_map);
}

void FittingWorkspace::set_fit_map(bool on) {
  fit_map_ = on;
  {
    const QSignalBlocker a(fit_map_action_), b(fit_map_box_);
    fit_map_action_->setChecked(on);
    fit_map_box_->setChecked(on);
  }
  if (on && (!result_ || running_stage_ != DrapeStage::kDraped) && !runner_.running())
    emit status(tr("The fit map shows once the garment is draped"));
  if (!runner_.running()) show_result();
}

// ---- export ----------------------------------------------------------------

bool FittingWorkspace::need_result(const QString& what) {
  if (result_ && body_ && running_stage_ == DrapeStage::kDraped) return true;
  emit error(what, tr("Simulate first: there is no draped garment to export."));
  return false;
}

void FittingWorkspace::export_glb(const fs::path& file) {
  export_mesh(file, tr("Export glTF"), write_drape_glb);
}

void FittingWorkspace::export_obj(const fs::path& file) {
  export_mesh(file, tr("Export OBJ"), write_drape_obj);
}

void FittingWorkspace::export_mesh(const fs::path& file, const QString& what,
                                   void (*write)(const fs::path&, const DrapeBody&,
                                                 const std::vector<const ClothModel*>&)) {
  if (!need_result(what)) return;
  try {
    write(file, *body_, {&result_->cloth});
    emit status(tr("Wrote %1").arg(to_qstring(file)));
  } catch (const std::exception& e) {
    emit error(what, QString::fromUtf8(e.what()));
  }
}

void FittingWorkspace::export_views(const fs::path& dir) {
  const double az = view_->azimuth(), el = view_->elevation(), zoom = view_->zoom();
  std::error_code ec;
  fs::create_directories(dir, ec);
  QStringList failed;
  for (const render::View v : render::all_views) {
    view_->set_view(v);
    const fs::path file = dir / (std::string(render::view_name(v)) + ".png");
    try {
      save_png(view_->snapshot(), file);
    } catch (const OutputError& e) {
      failed << QString::fromUtf8(e.what());
    }
  }
  view_->orbit(az, el);
  view_->set_zoom(zoom);
  if (!failed.isEmpty()) {
    emit error(tr("Export views"), failed.join("\n"));
  } else {
    emit status(tr("Wrote five views to %1").arg(to_qstring(dir)));
  }
}

}  // namespace toile::studio
