#pragma once
// The 3D fitting view: the body and the garment drawn by the core's
// SceneRenderer on a render thread of the view's own, in an offscreen
// OpenGL 3.3 context (render/offscreen.hpp: EGL, Mesa's llvmpipe without a
// GPU); the GUI thread only paints the latest finished picture. Left drag
// orbits, right or middle drag pans, the wheel zooms; the named views
// (front, back, sides, three-quarter) frame the body as the CLI's previews
// do. While a simulation runs the garment's vertices move in place (no
// re-upload); its topology changes once, when the sewn pieces are merged.
//
// Why not a QOpenGLWidget (issue 7 names one): a QOpenGLWidget makes Qt
// compose the whole top-level window through OpenGL on the GUI thread at
// every frame, and with a software renderer on a loaded two-core machine
// that composition and its swap took up to 108 ms per live frame
// (docs/benchmarks.md, Studio 3D): the event loop could not tick every
// 100 ms. Here the GUI thread never draws GL nor waits on the renderer or
// the simulation: it hands the latest state over and takes finished
// pictures through atomic pointers, and paints the newest.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include <Eigen/Geometry>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include "toile/render/camera.hpp"
#include "toile/render/scene_renderer.hpp"

namespace toile::studio {

class FitMapLegend;

/// A simulation frame of the garment: particle positions and normals and
/// the triangles over them (the layout of DrapeFrame).
struct GarmentFrame {
  std::vector<Eigen::Vector3d> positions, normals;
  std::vector<std::array<int, 3>> triangles;
};

class FittingView : public QWidget {
  Q_OBJECT

 public:
  explicit FittingView(QWidget* parent = nullptr);
  /// Stops the render thread (after its current picture).
  ~FittingView() override;

  /// Replaces the body (index 0 of the scene) and frames it.
  void set_body(render::SceneMesh body);
  /// Replaces the garment (the meshes after the body), e.g. the draped
  /// result with its uvs, texture or fit-map colours: one mesh, or one per
  /// piece, each with its own texture.
  void set_garment(std::vector<render::SceneMesh> garment);
  /// Moves the garment to a simulation frame. The same topology as the last
  /// frame only moves the vertices; another one replaces the mesh. The
  /// conversion and the upload happen on the render thread.
  void show_frame(GarmentFrame frame);
  void clear_garment();
  bool has_garment() const { return has_garment_; }

  /// Looks from a named view, zoom and pan reset.
  void set_view(render::View view);
  /// Orbit angles (degrees) and zoom (1: the body framed; < 1 closer).
  void orbit(double azimuth_degrees, double elevation_degrees);
  void set_zoom(double zoom);
  double azimuth() const { return azimuth_; }
  double elevation() const { return elevation_; }
  double zoom() const { return zoom_; }

  /// While a simulation runs, frames are drawn at half the resolution and
  /// scaled up, with a coarser body (its vertices clustered on a 2 cm grid):
  /// a quarter of the pixels and a fraction of the triangles, so that a
  /// software renderer keeps up with the cloth. At rest, full.
  void set_live(bool live);

  /// Shows the fit map's legend (the garment's colours are the caller's).
  void set_legend_visible(bool visible);

  /// Waits until the picture of the current state is drawn and shown (for
  /// snapshots, screenshots and tests; never called while live).
  void wait_drawn();
  /// The view as drawn now (wait_drawn first), legend included (device pixels).
  QImage snapshot();
  /// Pictures painted since construction (for a frame rate).
  int frames_painted() const { return frames_; }
  /// On the render thread: the longest picture so far (ms) that moved
  /// vertices only, and the longest that uploaded the scene.
  double longest_paint_ms() const { return longest_paint_ms_.load(); }
  double longest_upload_ms() const { return longest_upload_ms_.load(); }
  /// On the GUI thread: the longest paintEvent (ms).
  double longest_gui_paint_ms() const { return longest_gui_paint_ms_; }

 signals:
  /// The renderer failed (no OpenGL 3.3, a shader that did not build).
  void render_error(const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  // What the render thread draws next: the newest state, replacing what it
  // has not taken yet (a scene replaces earlier frames too).
  struct Request {
    std::uint64_t serial = 0;
    std::shared_ptr<const render::Scene> scene;  // non-null: upload this
    bool keep_garment = false;          // the scene has the body only: keep the garment drawn
    std::optional<GarmentFrame> frame;  // then move the garment so
    render::Camera camera;
    int width = 0, height = 0;  // device pixels of the picture
  };
  struct Picture {
    std::uint64_t serial = 0;
    QImage image;
  };

  render::Camera camera() const;
  // Hands the current state to the render thread (the scene too when `scene`).
  void request(bool scene, std::optional<GarmentFrame> frame = std::nullopt);
  void render_loop();
  // Shows the newest finished picture, if any; stops polling once the
  // pictures of every request are in.
  void take_picture();

  // GUI thread.
  render::SceneMesh body_, live_body_;  // the body, and its coarse stand-in while live
  std::vector<render::SceneMesh> garment_;
  bool has_garment_ = false, live_ = false;
  bool live_garment_ = false;      // the garment shown is a simulation frame's
  Eigen::AlignedBox3d frame_box_;  // what the camera frames: the body
  double azimuth_ = 0.0, elevation_ = 0.0, zoom_ = 1.0;
  Eigen::Vector3d pan_ = Eigen::Vector3d::Zero();
  QPointF last_mouse_;
  FitMapLegend* legend_ = nullptr;
  QImage image_;                    // the picture painted
  std::uint64_t serial_ = 0;        // of the newest request
  std::uint64_t shown_serial_ = 0;  // of the picture shown
  int frames_ = 0;
  double longest_gui_paint_ms_ = 0.0;
  bool failed_ = false;

  // Shared with the render thread, lock-free: the GUI thread never waits
  // on it (a lock held by a preempted lower-priority thread would stall the
  // GUI until that thread got a CPU again; so would Qt's event queue lock,
  // so the render thread posts no events: the GUI polls).
  std::atomic<Request*> pending_{nullptr};  // owned; swapped in by the GUI, out by the renderer
  std::atomic<Picture*> picture_{nullptr};  // owned; swapped in by the renderer, out by the GUI
  // Bumped (and notified) at each request and at quit; an int, the type
  // libstdc++ waits on with a futex directly (wider ones go through a pool).
  std::atomic<int> posted_{0};
  std::atomic<std::uint64_t> drawn_serial_{0};  // the newest request drawn (or failed)
  std::atomic<bool> quit_{false};
  std::atomic<bool> has_error_{false};
  QString error_;  // written by the renderer before has_error_
  QTimer poll_;    // takes finished pictures while some are due
  std::atomic<double> longest_paint_ms_{0.0}, longest_upload_ms_{0.0};
  std::thread thread_;
};

}  // namespace toile::studio
