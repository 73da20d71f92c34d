#include "studio/theme.hpp"

#include <QApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPixmap>
#include <QStyleFactory>

namespace toile::studio::theme {

void apply(QApplication& app) {
  app.setStyle(QStyleFactory::create("Fusion"));
  QPalette p;
  const QColor text(222, 222, 224), dim(130, 130, 134);
  p.setColor(QPalette::Window, kPanel);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, QColor(34, 34, 36));
  p.setColor(QPalette::AlternateBase, QColor(44, 44, 47));
  p.setColor(QPalette::ToolTipBase, QColor(30, 30, 32));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, QColor(60, 60, 64));
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, Qt::white);
  p.setColor(QPalette::Highlight, kAccent);
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::Link, kAccent);
  p.setColor(QPalette::PlaceholderText, dim);
  for (const auto role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText}) {
    p.setColor(QPalette::Disabled, role, dim);
  }
  app.setPalette(p);
  app.setStyleSheet(R"(
    QMainWindow::separator { background: #262628; width: 3px; height: 3px; }
    QDockWidget { titlebar-close-icon: none; color: #c8c8cc; font-weight: 600; }
    QDockWidget::title { background: #2c2c2f; padding: 5px 8px; text-align: left; }
    QToolBar { background: #2c2c2f; border: none; spacing: 2px; padding: 3px; }
    QToolBar::separator { background: #46464a; width: 1px; margin: 4px 6px; }
    QToolButton { border: 1px solid transparent; border-radius: 4px; padding: 3px; }
    QToolButton:hover { background: #3c3c40; border-color: #505055; }
    QToolButton:checked { background: #1f4f80; border-color: #2e86de; }
    QStatusBar { background: #2c2c2f; color: #a8a8ac; }
    QStatusBar::item { border: none; }
    QGroupBox { border: 1px solid #444448; border-radius: 5px; margin-top: 14px; padding-top: 6px; }
    QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; color: #9ea2aa;
                       font-weight: 600; }
    QListWidget { background: #2a2a2d; border: none; }
    QListWidget::item { border-radius: 4px; padding: 2px; color: #c8c8cc; }
    QListWidget::item:selected { background: #1f4f80; }
    QListWidget::item:hover { background: #3a3a3e; }
    QSlider::groove:horizontal { height: 4px; background: #1e1e20; border-radius: 2px; }
    QSlider::sub-page:horizontal { background: #2e86de; border-radius: 2px; }
    QSlider::handle:horizontal { background: #e0e0e4; width: 12px; margin: -5px 0; border-radius: 6px; }
    QMenu { background: #333336; border: 1px solid #48484c; }
    QMenu::item:selected { background: #2e86de; }
    QMenuBar { background: #2c2c2f; }
    QMenuBar::item:selected { background: #3c3c40; }
    QPushButton { background: #3c3c40; border: 1px solid #4a4a4e; border-radius: 4px;
                  padding: 4px 10px; color: #dedee0; }
    QPushButton:hover { background: #46464a; }
    QPushButton:checked { background: #1f4f80; border-color: #2e86de; }
    QPushButton:disabled { color: #7a7a7e; background: #343437; }
    QPushButton#accent { background: #2e86de; border-color: #3b93ea; font-weight: 600; }
    QPushButton#accent:hover { background: #3b93ea; }
    QPushButton#accent:disabled { background: #2a4560; color: #9aa6b2; }
    QLabel#muted { color: #9a9aa0; }
    QWidget#workspace-panel { background: #2c2c2f; }
    QToolButton#workspace { padding: 3px 12px; font-weight: 600; }
  )");
}

namespace {

// A path through `points`, closed back to the first when `closed`.
QPainterPath path_through(std::initializer_list<QPointF> points, bool closed) {
  QPainterPath path;
  for (const QPointF& p : points) {
    if (path.elementCount() == 0) {
      path.moveTo(p);
    } else {
      path.lineTo(p);
    }
  }
  if (closed) path.closeSubpath();
  return path;
}

// The tools' icons (select, region, mesh and the mesh toggles, snap, pan).
bool draw_tool_icon(QPainter& p, const QString& name, const QPen& pen, const QColor& accent) {
  if (name == "select") {
    p.setBrush(QColor(225, 225, 230));
    p.drawPath(path_through(
        {{9, 5}, {9, 26}, {14, 21}, {18, 29}, {21, 27.5}, {17, 19.5}, {24, 19.5}}, true));
  } else if (name == "region") {
    const QPointF pts[] = {{6, 24}, {10, 7}, {22, 5}, {27, 18}, {17, 27}};
    p.drawPolygon(pts, 5);
    p.setBrush(accent);
    p.setPen(Qt::NoPen);
    for (const QPointF& q : pts) p.drawEllipse(q, 2.6, 2.6);
  } else if (name == "mesh" || name == "meshes" || name == "reset-mesh") {
    for (int i = 0; i < 3; ++i) {
      const double t = 6 + i * 10;
      QPainterPath h, v;
      h.moveTo(5, t);
      h.cubicTo(12, t - (i == 1 ? 4 : 0), 20, t + (i == 1 ? 4 : 0), 27, t);
      v.moveTo(t, 5);
      v.cubicTo(t + (i == 1 ? 4 : 0), 12, t - (i == 1 ? 4 : 0), 20, t, 27);
      p.drawPath(h);
      p.drawPath(v);
    }
    if (name == "mesh") {
      p.setBrush(kHighlight);
      p.setPen(Qt::NoPen);
      p.drawEllipse(QPointF(16, 16), 3.5, 3.5);
    }
    if (name == "reset-mesh") {
      p.setPen(QPen(kHighlight, 2.2, Qt::SolidLine, Qt::RoundCap));
      p.drawArc(QRectF(17, 17, 12, 12), 30 * 16, 270 * 16);
    }
  } else if (name == "snap") {
    p.setPen(QPen(QColor(225, 225, 230), 1.6, Qt::DashLine));
    p.drawRect(QRectF(4, 4, 24, 24));
    p.setPen(pen);
    p.setBrush(accent);  // a garment silhouette
    p.drawPath(path_through({{12, 8}, {20, 8}, {19, 14}, {24, 25}, {8, 25}, {13, 14}}, true));
  } else if (name == "pan") {
    p.drawLine(QPointF(16, 4), QPointF(16, 28));
    p.drawLine(QPointF(4, 16), QPointF(28, 16));
    for (const auto& [a, b, c] : {std::tuple{QPointF(12, 8), QPointF(16, 4), QPointF(20, 8)},
                                  std::tuple{QPointF(12, 24), QPointF(16, 28), QPointF(20, 24)},
                                  std::tuple{QPointF(8, 12), QPointF(4, 16), QPointF(8, 20)},
                                  std::tuple{QPointF(24, 12), QPointF(28, 16), QPointF(24, 20)}}) {
      const QPointF tri[] = {a, b, c};
      p.drawPolyline(tri, 3);
    }
  } else {
    return false;
  }
  return true;
}

// The document commands' icons (new, open, save, export, undo, redo).
bool draw_document_icon(QPainter& p, const QString& name, const QColor& accent) {
  if (name == "new" || name == "open" || name == "save" || name == "export") {
    if (name == "open") {
      p.drawPath(path_through({{4, 9}, {12, 9}, {14, 12}, {27, 12}, {27, 26}, {4, 26}}, true));
    } else if (name == "save") {
      p.drawRoundedRect(QRectF(5, 5, 22, 22), 2, 2);
      p.drawRect(QRectF(10, 5, 12, 7));
      p.setBrush(accent);
      p.drawRect(QRectF(9, 17, 14, 10));
    } else {
      p.drawPath(path_through({{8, 4}, {20, 4}, {25, 9}, {25, 28}, {8, 28}}, true));
      if (name == "new") {
        p.setPen(QPen(accent, 2.2));
        p.drawLine(QPointF(16.5, 12), QPointF(16.5, 22));
        p.drawLine(QPointF(11.5, 17), QPointF(21.5, 17));
      } else {
        p.setPen(QPen(accent, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawLine(QPointF(16.5, 11), QPointF(16.5, 23));
        p.drawLine(QPointF(12, 18.5), QPointF(16.5, 23));
        p.drawLine(QPointF(21, 18.5), QPointF(16.5, 23));
      }
    }
  } else if (name == "undo" || name == "redo") {
    if (name == "redo") {
      p.translate(32, 0);
      p.scale(-1, 1);
    }
    p.drawArc(QRectF(8, 9, 18, 16), 90 * 16, -200 * 16);
    p.drawLine(QPointF(17, 9), QPointF(12, 5));
    p.drawLine(QPointF(17, 9), QPointF(12, 13));
  } else {
    return false;
  }
  return true;
}

// The view commands' icons (fit, 1:1, zoom, regions, original, split).
bool draw_view_icon(QPainter& p, const QString& name, const QColor& accent) {
  if (name == "fit") {
    for (const auto& [x, y, dx, dy] : {std::tuple{5, 5, 1, 1}, std::tuple{27, 5, -1, 1},
                                       std::tuple{5, 27, 1, -1}, std::tuple{27, 27, -1, -1}}) {
      p.drawLine(QPointF(x, y), QPointF(x + 7 * dx, y));
      p.drawLine(QPointF(x, y), QPointF(x, y + 7 * dy));
    }
  } else if (name == "actual") {
    QFont f = p.font();
    f.setPixelSize(13);
    f.setBold(true);
    p.setFont(f);
    p.drawRoundedRect(QRectF(3, 7, 26, 18), 3, 3);
    p.drawText(QRectF(3, 7, 26, 18), Qt::AlignCenter, "1:1");
  } else if (name == "zoom-in" || name == "zoom-out") {
    p.drawEllipse(QRectF(5, 5, 16, 16));
    p.drawLine(QPointF(19, 19), QPointF(27, 27));
    p.drawLine(QPointF(9, 13), QPointF(17, 13));
    if (name == "zoom-in") p.drawLine(QPointF(13, 9), QPointF(13, 17));
  } else if (name == "regions") {
    p.setBrush(QColor(46, 134, 222, 90));
    p.drawEllipse(QRectF(4, 8, 16, 16));
    p.drawEllipse(QRectF(12, 8, 16, 16));
  } else if (name == "original") {
    p.drawEllipse(QRectF(4, 9, 24, 14));
    p.setBrush(accent);
    p.drawEllipse(QPointF(16, 16), 4, 4);
  } else if (name == "split") {
    p.drawRect(QRectF(4, 6, 24, 20));
    p.fillRect(QRectF(4, 6, 12, 20), accent);
    p.drawLine(QPointF(16, 3), QPointF(16, 29));
  } else {
    return false;
  }
  return true;
}

// The workspaces' icons (simulate, pattern, fitting).
bool draw_workspace_icon(QPainter& p, const QString& name, const QPen& pen) {
  if (name == "simulate") {
    p.setBrush(QColor(225, 225, 230));
    p.drawPath(path_through({{10, 6}, {26, 16}, {10, 26}}, true));
  } else if (name == "pattern") {
    // A bodice piece on a grid.
    p.setPen(QPen(QColor(110, 110, 116), 1.0));
    for (int i = 6; i <= 26; i += 5) {
      p.drawLine(QPointF(i, 4), QPointF(i, 28));
      p.drawLine(QPointF(4, i), QPointF(28, i));
    }
    p.setPen(pen);
    p.setBrush(QColor(46, 134, 222, 110));
    p.drawPath(path_through({{8, 26}, {8, 10}, {13, 6}, {19, 6}, {24, 10}, {24, 26}}, true));
  } else if (name == "fitting") {
    // A dress form.
    p.drawEllipse(QRectF(13, 3, 6, 6));
    p.setBrush(QColor(46, 134, 222, 110));
    p.drawPath(path_through({{11, 11}, {21, 11}, {19, 18}, {25, 28}, {7, 28}, {13, 18}}, true));
  } else {
    return false;
  }
  return true;
}

// Draws one icon into a 32 × 32 box with a light stroke.
void draw(QPainter& p, const QString& name) {
  const QPen pen(QColor(225, 225, 230), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  const QColor accent = kAccent.lighter(130);
  // Each group draws its own icons and says whether the name was one of them.
  draw_tool_icon(p, name, pen, accent) || draw_document_icon(p, name, accent) ||
      draw_view_icon(p, name, accent) || draw_workspace_icon(p, name, pen);
}

}  // namespace

QIcon icon(const QString& name) {
  QIcon out;
  for (const int side : {32, 64}) {
    QPixmap pm(side, side);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(side / 32.0, side / 32.0);
    draw(p, name);
    p.end();
    out.addPixmap(pm);
  }
  return out;
}

}  // namespace toile::studio::theme
