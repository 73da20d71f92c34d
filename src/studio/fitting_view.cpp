#include "studio/fitting_view.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "studio/low_priority.hpp"
#include "studio/theme.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/error.hpp"
#include "toile/render/offscreen.hpp"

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

// The garment's look while a simulation moves it (the result's look is the
// caller's): cloth, matte, two-sided.
render::SceneMesh live_garment_mesh(const std::vector<std::array<int, 3>>& triangles) {
  render::SceneMesh m;
  m.base_color = Eigen::Vector3f(0.05f, 0.22f, 0.30f);
  m.two_sided = true;
  m.shininess = 8.0f;
  m.specular = 0.05f;
  m.indices.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int v : t) m.indices.push_back(static_cast<std::uint32_t>(v));
  return m;
}

// Moves the scene's garment (index 1) to `frame`; a new topology (the first
// frame, or the pieces merged) replaces the mesh. Returns whether the scene
// must be uploaded again (else only the garment's vertices).
bool apply_frame(render::Scene& scene, std::vector<std::array<int, 3>>& triangles,
                 const GarmentFrame& frame) {
  if (scene.meshes.empty() || frame.positions.empty() ||
      frame.normals.size() != frame.positions.size())
    return false;
  const bool same = scene.meshes.size() == 2 && frame.triangles == triangles &&
                    scene.meshes[1].positions.size() == 3 * frame.positions.size();
  if (!same) {
    scene.meshes.resize(2);
    scene.meshes[1] = live_garment_mesh(frame.triangles);
    triangles = frame.triangles;
  }
  render::SceneMesh& g = scene.meshes[1];
  g.positions.resize(3 * frame.positions.size());
  g.normals.resize(3 * frame.positions.size());
  for (std::size_t i = 0; i < frame.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      g.positions[3 * i + k] = static_cast<float>(frame.positions[i][k]);
      g.normals[3 * i + k] = static_cast<float>(frame.normals[i][k]);
    }
  }
  return !same;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

const Eigen::Vector3f kBackground(0.085f, 0.088f, 0.095f);

constexpr int kRenderNice = 5;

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

FittingView::FittingView(QWidget* parent) : QWidget(parent) {
  // Every pixel is the picture's: no background to paint under it.
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
  legend_ = new FitMapLegend(this);
  legend_->hide();
  // As often as the frame timer of a run: a picture waits at most this long.
  poll_.setInterval(15);
  connect(&poll_, &QTimer::timeout, this, &FittingView::take_picture);
  set_view(render::View::three_quarter);
  thread_ = std::thread([this] { render_loop(); });
}

FittingView::~FittingView() {
  quit_ = true;
  ++posted_;
  posted_.notify_all();
  thread_.join();
  delete pending_.exchange(nullptr);
  delete picture_.exchange(nullptr);
}

// ---- the render thread ------------------------------------------------------

void FittingView::render_loop() {
  // The context and the renderer live and die on this thread. No
  // multisampling: on a software renderer (Mesa's llvmpipe) 4× MSAA made a
  // frame four times slower (176 against 40 ms at 1280 × 800 on a loaded
  // 2-core machine), too slow to follow the cloth.
  //
  // Below the GUI thread and the display server, which answer the user:
  // Mesa's rasterizer threads, started with the context, inherit it.
  lower_thread_priority(kRenderNice);
  std::unique_ptr<render::OffscreenRenderer> renderer;
  QString error;
  try {
    renderer = std::make_unique<render::OffscreenRenderer>(1);
  } catch (const std::exception& e) {
    error = QString::fromUtf8(e.what());
  }
  render::Scene scene;  // as uploaded
  std::vector<std::array<int, 3>> frame_triangles;
  for (;;) {
    const int seen = posted_.load();
    if (quit_) return;
    const std::unique_ptr<Request> taken(pending_.exchange(nullptr));
    if (!taken) {
      posted_.wait(seen);  // until the next request (or quit)
      continue;
    }
    Request& r = *taken;
    Picture out;
    out.serial = r.serial;
    if (renderer && r.width >= 1 && r.height >= 1) {
      try {
        const auto start = std::chrono::steady_clock::now();
        bool upload = false;
        if (r.scene) {
          std::vector<render::SceneMesh> kept;
          if (r.keep_garment && scene.meshes.size() > 1)
            kept.assign(std::make_move_iterator(scene.meshes.begin() + 1),
                        std::make_move_iterator(scene.meshes.end()));
          scene = *r.scene;
          if (!kept.empty() && !scene.meshes.empty()) {
            scene.meshes.resize(1);
            for (render::SceneMesh& m : kept) scene.meshes.push_back(std::move(m));
          } else {
            frame_triangles.clear();
          }
          upload = true;
        }
        if (r.frame) {
          if (apply_frame(scene, frame_triangles, *r.frame)) {
            upload = true;
          } else if (!upload && scene.meshes.size() > 1) {
            renderer->update_vertices(1, scene.meshes[1].positions, scene.meshes[1].normals);
          }
        }
        if (upload) renderer->set_scene(scene);
        const render::RenderImage img = renderer->render(r.camera, r.width, r.height);
        out.image = QImage(img.rgba.data(), img.width, img.height, 4 * img.width,
                           QImage::Format_RGBA8888)
                        .convertToFormat(QImage::Format_RGB32);  // a copy, as painted
        const double ms = ms_since(start);
        std::atomic<double>& longest = upload ? longest_upload_ms_ : longest_paint_ms_;
        if (ms > longest.load()) longest.store(ms);
      } catch (const std::exception& e) {
        error = QString::fromUtf8(e.what());
      }
    }
    if (!out.image.isNull()) delete picture_.exchange(new Picture(std::move(out)));
    drawn_serial_ = r.serial;
    if (!error.isEmpty() && !has_error_) {
      error_ = error;
      has_error_ = true;  // shown by the GUI's poll, once
    }
    // Without a context nothing draws, but requests are still answered.
    error.clear();
  }
}

// ---- the GUI thread ---------------------------------------------------------

void FittingView::request(bool scene, std::optional<GarmentFrame> frame) {
  Request r;
  r.serial = ++serial_;
  if (scene) {
    auto s = std::make_shared<render::Scene>();
    s->background = kBackground;
    if (!body_.positions.empty()) {
      s->meshes.push_back(live_ ? live_body_ : body_);
      if (!live_garment_)
        for (const render::SceneMesh& g : garment_) s->meshes.push_back(g);
    }
    r.keep_garment = live_garment_;
    r.scene = std::move(s);
  }
  r.frame = std::move(frame);
  r.camera = camera();
  const double dpr = devicePixelRatioF();
  r.width = static_cast<int>(std::lround(width() * dpr));
  r.height = static_cast<int>(std::lround(height() * dpr));
  if (live_ && r.width >= 4 && r.height >= 4) {
    r.width /= 2;
    r.height /= 2;
  }
  // What the render thread has not taken yet: a scene still has to be
  // uploaded, and a frame applied unless a newer scene replaces it. Only
  // this thread puts requests in, so after taking the old one out the slot
  // stays empty until the merged one goes in.
  if (const std::unique_ptr<Request> old(pending_.exchange(nullptr)); old) {
    if (!r.scene) {
      r.scene = std::move(old->scene);
      r.keep_garment = old->keep_garment;
      if (!r.frame) r.frame = std::move(old->frame);
    }
  }
  delete pending_.exchange(new Request(std::move(r)));
  ++posted_;
  posted_.notify_one();
  if (!poll_.isActive()) poll_.start();
}

void FittingView::take_picture() {
  if (has_error_ && !failed_) {
    failed_ = true;
    emit render_error(error_);
  }
  const std::uint64_t drawn = drawn_serial_.load();
  if (const std::unique_ptr<Picture> p(picture_.exchange(nullptr)); p) {
    image_ = std::move(p->image);
    shown_serial_ = p->serial;
    ++frames_;
    update();
  }
  // Every request drawn and its picture taken: nothing more to wait for.
  if (drawn >= serial_ && !picture_.load()) poll_.stop();
}

void FittingView::wait_drawn() {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (drawn_serial_.load() < serial_ && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  take_picture();
}

void FittingView::set_body(render::SceneMesh body) {
  body_ = std::move(body);
  live_body_ = clustered(body_, kLiveBodyCellM);
  frame_box_.setEmpty();
  const std::vector<float>& p = body_.positions;
  for (std::size_t i = 0; i + 2 < p.size(); i += 3)
    frame_box_.extend(Eigen::Vector3d(p[i], p[i + 1], p[i + 2]));
  request(true);
}

void FittingView::set_garment(std::vector<render::SceneMesh> garment) {
  if (body_.positions.empty()) return;
  garment_ = std::move(garment);
  has_garment_ = !garment_.empty();
  live_garment_ = false;
  request(true);
}

void FittingView::clear_garment() {
  garment_.clear();
  has_garment_ = live_garment_ = false;
  request(true);
}

void FittingView::show_frame(GarmentFrame frame) {
  if (body_.positions.empty() || frame.positions.empty() ||
      frame.normals.size() != frame.positions.size())
    return;
  has_garment_ = live_garment_ = true;
  request(false, std::move(frame));
}

void FittingView::set_view(render::View view) {
  const render::OrbitAngles a = render::view_angles(view);
  azimuth_ = a.azimuth_degrees;
  elevation_ = a.elevation_degrees;
  zoom_ = 1.0;
  pan_.setZero();
  request(false);
}

void FittingView::orbit(double azimuth_degrees, double elevation_degrees) {
  azimuth_ = std::remainder(azimuth_degrees, 360.0);
  elevation_ = std::clamp(elevation_degrees, -85.0, 85.0);
  request(false);
}

void FittingView::set_zoom(double zoom) {
  zoom_ = std::clamp(zoom, 0.08, 4.0);
  request(false);
}

void FittingView::set_live(bool live) {
  if (live == live_) return;
  live_ = live;
  request(true);
}

void FittingView::set_legend_visible(bool visible) {
  legend_->setVisible(visible);
  legend_->move((width() - legend_->width()) / 2, height() - legend_->height() - 18);
}

QImage FittingView::snapshot() {
  wait_drawn();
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

void FittingView::paintEvent(QPaintEvent*) {
  const auto start = std::chrono::steady_clock::now();
  QPainter p(this);
  if (image_.isNull()) {
    p.fillRect(rect(), QColor::fromRgbF(0.32f, 0.33f, 0.34f));
  } else {
    // A live picture has half the pixels: scaled up, fast; at rest 1:1.
    p.drawImage(QRectF(rect()), image_);
  }
  longest_gui_paint_ms_ = std::max(longest_gui_paint_ms_, ms_since(start));
}

void FittingView::resizeEvent(QResizeEvent*) {
  legend_->move((width() - legend_->width()) / 2, height() - legend_->height() - 18);
  request(false);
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
    request(false);
  }
}

void FittingView::wheelEvent(QWheelEvent* event) {
  set_zoom(zoom_ * std::pow(0.9, event->angleDelta().y() / 120.0));
}

}  // namespace toile::studio
