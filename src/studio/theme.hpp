#pragma once
// The studio's look: a dark neutral theme (as image and 3D tools use, so
// that the photo's colours are judged against grey, not against a bright
// window), its accent colours, and the tool icons drawn as vector paths.

#include <QColor>
#include <QIcon>
#include <QString>

class QApplication;

namespace toile::studio::theme {

inline const QColor kCanvas{38, 38, 40};
inline const QColor kPanel{50, 50, 53};
inline const QColor kAccent{46, 134, 222};
inline const QColor kHighlight{255, 170, 40};
inline const QColor kOk{80, 200, 120};
inline const QColor kError{235, 64, 52};

/// Sets the Fusion style, the dark palette and the style sheet.
void apply(QApplication& app);

/// An icon by name: "select", "region", "mesh", "snap", "pan", "new",
/// "open", "save", "export", "undo", "redo", "fit", "actual", "zoom-in",
/// "zoom-out", "regions", "meshes", "original", "split", "reset-mesh",
/// "simulate", "pattern", "fitting".
QIcon icon(const QString& name);

}  // namespace toile::studio::theme
