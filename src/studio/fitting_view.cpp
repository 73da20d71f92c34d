#include "studio/fitting_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include "studio/theme.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/error.hpp"

namespace toile::studio {
namespace {

// The mesh with its vertices clustered on a grid of `cell` (m): one vertex
// per occupied cell at the mean of its vertices, triangles that collapse
// dropped (Rossignac & Borrel 1993, "Multi-resolution 3D approximations
// for rendering complex scenes").
render::SceneMesh clustered(const render::SceneMesh& mesh, float cell) {
  render::SceneMesh out = mesh;
  out.positions.clear();
  out.normals.clear();
  out.indices.clear();
  out.uvs.clear();
  out.colors.clear();
  std::map<std::array<int, 3>, std::uint32_t> cluster_of;
  std::vector<std::uint32_t> remap(mesh.positions.size() / 3);
  std::vector<float> count;
  for (std::size_t v = 0; v < remap.size(); ++v) {
    std::array<int, 3> key{};
    for (int k = 0; k < 3; ++k)
      key[static_cast<std::size_t>(k)] =
          static_cast<int>(std::floor(mesh.positions[3 * v + k] / cell));
    const auto [it, added] = cluster_of.try_emplace(key, static_cast<std::uint32_t>(count.size()));
    if (added) {
      count.push_back(0.0f);
      out.positions.insert(out.positions.end(), 3, 0.0f);
      out.normals.insert(out.normals.end(), 3, 0.0f);
    }
    remap[v] = it->second;
    count[it->second] += 1.0f;
    for (int k = 0; k < 3; ++k) {
      out.positions[3 * it->second + k] += mesh.positions[3 * v + k];
      out.normals[3 * it->second + k] += mesh.normals[3 * v + k];
    }
  }
  for (std::size_t c = 0; c < count.size(); ++c) {
    const Eigen::Vector3f n =
        Eigen::Vector3f(out.normals[3 * c], out.normals[3 * c + 1], out.normals[3 * c + 2])
            .normalized();
    for (int k = 0; k < 3; ++k) {
      out.positions[3 * c + k] /= count[c];
      out.normals[3 * c + k] = std::isfinite(n[k]) ? n[k] : (k == 1 ? 1.0f : 0.0f);
    }
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]],
                        c = remap[mesh.indices[t + 2]];
    if (a != b && b != c && a != c) out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

// The live body's grid: coarse enough to cut the triangles to about a
// quarter (the women-38 avatar: 42,692 to 9,830), fine enough that the body
// keeps its shape under the cloth.
constexpr float kLiveBodyCellM = 0.02f;

}  // namespace

// The fit map's colour ramp from compression to stretch, labelled in
// percent, over the bottom of the view.
class FitMapLegend : public QWidget {
 public:
  explicit FitMapLegend(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setFixedSize(360, 54);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(30, 30, 32, 215));
    p.drawRoundedRect(rect(), 6, 6);
    const QRect bar(14, 26, width() - 28, 12);
    for (int x = 0; x < bar.width(); ++x) {
      const double strain = kFitMapFullScale * (2.0 * x / (bar.width() - 1) - 1.0);
      const Eigen::Vector3f c = fit_map_colour(strain, kFitMapFullScale);
      p.setPen(QColor(render::encode_srgb8(c.x()), render::encode_srgb8(c.y()),
                      render::encode_srgb8(c.z())));
      p.drawLine(bar.left() + x, bar.top(), bar.left() + x, bar.bottom());
    }
    p.setPen(QColor(225, 225, 228));
    QFont f = font();
    f.setPointSizeF(8.5);
    p.setFont(f);
    const int percent = static_cast<int>(std::lround(100 * kFitMapFullScale));
    const QRect labels(bar.left(), 6, bar.width(), 18);
    p.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, QString("−%1% compressed").arg(percent));
    p.drawText(labels, Qt::AlignHCenter | Qt::AlignVCenter, tr("Strain"));
    p.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QString("+%1% stretched").arg(percent));
  }
};

FittingView::FittingView(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // No multisampling: on a software renderer (Mesa's llvmpipe) 4× MSAA
  // made a frame of the live view four times slower (176 against 40 ms at
  // 1280 × 800 on a loaded 2-core machine), too slow to follow the cloth.
  setFormat(format);
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  legend_ = new FitMapLegend(this);
  legend_->hide();
  scene_.background = Eigen::Vector3f(0.085f, 0.088f, 0.095f);
  set_view(render::View::three_quarter);
}

FittingView::~FittingView() {
  // QOpenGLWidget's destructor destroys the context after this one has run:
  // its aboutToBeDestroyed must not call back into a FittingView that is
  // gone (UBSan), so the connection goes first.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  release_gl();
}

void FittingView::release_gl() {
  if (!renderer_) return;
  // The renderer frees its GL objects: its context must be current.
  makeCurrent();
  renderer_.reset();
  live_fbo_.reset();
  doneCurrent();
}

void FittingView::set_body(render::SceneMesh body) {
  body_ = std::move(body);
  live_body_ = clustered(body_, kLiveBodyCellM);
  if (scene_.meshes.empty()) {
    scene_.meshes.push_back(live_ ? live_body_ : body_);
  } else {
    scene_.meshes[0] = live_ ? live_body_ : body_;
  }
  frame_box_.setEmpty();
  const std::vector<float>& p = scene_.meshes[0].positions;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3)
    frame_box_.extend(Eigen::Vector3d(p[i], p[i + 1], p[i + 2]));
  scene_dirty_ = true;
  update();
}

void FittingView::set_garment(render::SceneMesh garment) {
  if (scene_.meshes.empty()) return;
  scene_.meshes.resize(2);
  scene_.meshes[1] = std::move(garment);
  frame_triangles_.clear();
  scene_dirty_ = true;
  update();
}

void FittingView::clear_garment() {
  if (scene_.meshes.size() > 1) scene_.meshes.resize(1);
  frame_triangles_.clear();
  scene_dirty_ = true;
  update();
}

void FittingView::show_frame(const std::vector<Eigen::Vector3d>& positions,
                             const std::vector<Eigen::Vector3d>& normals,
                             const std::vector<std::array<int, 3>>& triangles) {
  if (scene_.meshes.empty() || positions.empty() || normals.size() != positions.size()) return;
  render::SceneMesh* g = scene_.meshes.size() > 1 ? &scene_.meshes[1] : nullptr;
  const bool same =
      g && triangles == frame_triangles_ && g->positions.size() == 3 * positions.size();
  if (!same) {
    // New topology (the first frame, or the pieces merged): a new mesh.
    render::SceneMesh m;
    m.base_color = Eigen::Vector3f(0.05f, 0.22f, 0.30f);
    m.two_sided = true;
    m.shininess = 8.0f;
    m.specular = 0.05f;
    for (const auto& t : triangles)
      for (int v : t) m.indices.push_back(static_cast<std::uint32_t>(v));
    scene_.meshes.resize(2);
    scene_.meshes[1] = std::move(m);
    g = &scene_.meshes[1];
    frame_triangles_ = triangles;
    scene_dirty_ = true;
  } else {
    vertices_dirty_ = true;
  }
  g->positions.resize(3 * positions.size());
  g->normals.resize(3 * positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      g->positions[3 * i + k] = static_cast<float>(positions[i][k]);
      g->normals[3 * i + k] = static_cast<float>(normals[i][k]);
    }
  }
  update();
}

void FittingView::set_view(render::View view) {
  const render::OrbitAngles a = render::view_angles(view);
  azimuth_ = a.azimuth_degrees;
  elevation_ = a.elevation_degrees;
  zoom_ = 1.0;
  pan_.setZero();
  update();
}

void FittingView::orbit(double azimuth_degrees, double elevation_degrees) {
  azimuth_ = std::remainder(azimuth_degrees, 360.0);
  elevation_ = std::clamp(elevation_degrees, -85.0, 85.0);
  update();
}

void FittingView::set_zoom(double zoom) {
  zoom_ = std::clamp(zoom, 0.08, 4.0);
  update();
}

void FittingView::set_live(bool live) {
  if (live == live_) return;
  live_ = live;
  if (!scene_.meshes.empty()) {
    scene_.meshes[0] = live ? live_body_ : body_;
    scene_dirty_ = true;
  }
  update();
}

void FittingView::set_legend_visible(bool visible) {
  legend_->setVisible(visible);
  resizeGL(width(), height());
}

QImage FittingView::snapshot() {
  return grab().toImage();
}

render::Camera FittingView::camera() const {
  Eigen::AlignedBox3d box = frame_box_;
  if (box.isEmpty())
    box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.3, 0, -0.2), Eigen::Vector3d(0.3, 1.7, 0.2));
  const double aspect = std::max(1, width()) / static_cast<double>(std::max(1, height()));
  render::Camera c = render::orbit_camera(box, azimuth_, elevation_, aspect);
  c.eye = c.target + zoom_ * (c.eye - c.target) + pan_;
  c.target += pan_;
  c.near_m = std::max(0.01, 0.05 * zoom_);
  return c;
}

void FittingView::initializeGL() {
  try {
    renderer_ = std::make_unique<render::SceneRenderer>();
  } catch (const std::exception& e) {
    failed_ = true;
    emit render_error(QString::fromUtf8(e.what()));
  }
  // The context goes with the widget's window: free the GL objects first.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { release_gl(); });
  scene_dirty_ = true;
}

void FittingView::paintGL() {
  if (!renderer_) return;
  const auto start = std::chrono::steady_clock::now();
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(std::lround(width() * dpr));
  const int h = static_cast<int>(std::lround(height() * dpr));
  try {
    const bool upload = scene_dirty_;
    if (scene_dirty_) {
      renderer_->set_scene(scene_);
    } else if (vertices_dirty_) {
      renderer_->update_vertices(1, scene_.meshes[1].positions, scene_.meshes[1].normals);
    }
    scene_dirty_ = vertices_dirty_ = false;
    if (live_ && w >= 4 && h >= 4) {
      const QSize half(w / 2, h / 2);
      if (!live_fbo_ || live_fbo_->size() != half)
        live_fbo_ =
            std::make_unique<QOpenGLFramebufferObject>(half, QOpenGLFramebufferObject::Depth);
      live_fbo_->bind();
      renderer_->draw(camera(), half.width(), half.height());
      // Into the widget's own framebuffer (the context's default here).
      QOpenGLFramebufferObject::blitFramebuffer(nullptr, QRect(0, 0, w, h), live_fbo_.get(),
                                                QRect(QPoint(0, 0), half), GL_COLOR_BUFFER_BIT,
                                                GL_LINEAR);
    } else {
      renderer_->draw(camera(), w, h);
    }
    // glFinish: the time of the drawing itself, not of queueing it.
    context()->functions()->glFinish();
    ++frames_;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (upload)
      longest_upload_ms_ = std::max(longest_upload_ms_, ms);
    else
      longest_paint_ms_ = std::max(longest_paint_ms_, ms);
  } catch (const std::exception& e) {
    // Shown once; the next edit of the scene tries again.
    scene_dirty_ = false;
    if (!failed_) emit render_error(QString::fromUtf8(e.what()));
    failed_ = true;
  }
}

void FittingView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int lw = static_cast<int>(w / dpr), lh = static_cast<int>(h / dpr);
  legend_->move((lw - legend_->width()) / 2, lh - legend_->height() - 18);
}

void FittingView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->position();
}

void FittingView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF d = event->position() - last_mouse_;
  last_mouse_ = event->position();
  if (event->buttons() & Qt::LeftButton) {
    orbit(azimuth_ - 0.4 * d.x(), elevation_ + 0.3 * d.y());
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // Pan in the image plane, by as much as the cursor moves at the target.
    const render::Camera c = camera();
    const Eigen::Vector3d forward = (c.target - c.eye).normalized();
    const Eigen::Vector3d right = forward.cross(c.up).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    const double metres_per_pixel = 2.0 * (c.target - c.eye).norm() *
                                    std::tan(c.fov_y_degrees * M_PI / 360.0) /
                                    std::max(1, height());
    pan_ += metres_per_pixel * (-d.x() * right + d.y() * up);
    update();
  }
}

void FittingView::wheelEvent(QWheelEvent* event) {
  set_zoom(zoom_ * std::pow(0.9, event->angleDelta().y() / 120.0));
}

}  // namespace toile::studio
