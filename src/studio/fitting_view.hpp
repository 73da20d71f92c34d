#pragma once
// The 3D fitting view: the body and the garment drawn by the core's
// SceneRenderer in the widget's own OpenGL 3.3 context. Left drag orbits,
// right or middle drag pans, the wheel zooms; the named views (front, back,
// sides, three-quarter) frame the body as the CLI's previews do. While a
// simulation runs the garment's vertices move in place (no re-upload); its
// topology changes once, when the sewn pieces are merged.

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <QImage>
#include <QOpenGLFramebufferObject>
#include <QOpenGLWidget>

#include "toile/render/camera.hpp"
#include "toile/render/scene_renderer.hpp"

namespace toile::studio {

class FitMapLegend;

class FittingView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit FittingView(QWidget* parent = nullptr);
  ~FittingView() override;

  /// Replaces the body (index 0 of the scene) and frames it.
  void set_body(render::SceneMesh body);
  /// Replaces the garment (index 1), e.g. the draped result with its uvs,
  /// texture or fit-map colours.
  void set_garment(render::SceneMesh garment);
  /// Moves the garment to a simulation frame: positions and normals of the
  /// particles and the triangles over them. The same topology as the last
  /// frame only moves the vertices; another one replaces the mesh.
  void show_frame(const std::vector<Eigen::Vector3d>& positions,
                  const std::vector<Eigen::Vector3d>& normals,
                  const std::vector<std::array<int, 3>>& triangles);
  void clear_garment();
  bool has_garment() const { return scene_.meshes.size() > 1; }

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
  /// software renderer keeps up and the GUI thread stays free for the user.
  /// At rest, full.
  void set_live(bool live);

  /// Shows the fit map's legend (the garment's colours are the caller's).
  void set_legend_visible(bool visible);

  /// The view as drawn, legend included (device pixels).
  QImage snapshot();
  /// Frames painted since construction (for a frame rate).
  int frames_painted() const { return frames_; }
  /// The longest paint so far (ms) that moved vertices only, and the
  /// longest that uploaded the scene.
  double longest_paint_ms() const { return longest_paint_ms_; }
  double longest_upload_ms() const { return longest_upload_ms_; }

 signals:
  /// The renderer failed (no OpenGL 3.3, a shader that did not build).
  void render_error(const QString& text);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  render::Camera camera() const;
  void release_gl();

  render::Scene scene_;
  render::SceneMesh body_, live_body_;  // the body, and its coarse stand-in while live
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<QOpenGLFramebufferObject> live_fbo_;  // the half-resolution live frame
  bool live_ = false;
  bool scene_dirty_ = true, vertices_dirty_ = false;
  std::vector<std::array<int, 3>> frame_triangles_;
  Eigen::AlignedBox3d frame_box_;  // what the camera frames: the body
  double azimuth_ = 0.0, elevation_ = 0.0, zoom_ = 1.0;
  Eigen::Vector3d pan_ = Eigen::Vector3d::Zero();
  QPointF last_mouse_;
  FitMapLegend* legend_ = nullptr;
  int frames_ = 0;
  double longest_paint_ms_ = 0.0, longest_upload_ms_ = 0.0;
  bool failed_ = false;
};

}  // namespace toile::studio
