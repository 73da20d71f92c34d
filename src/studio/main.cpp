// toile-studio [DOC.xml] [--screenshot OUT.png] [--size WxH] [--tool T]: the desktop app. Without a
// document it opens the library's sample; with --screenshot it writes a PNG
// of the whole window once the mapping is shown, then exits.
// toile-studio --drape PATTERN|SAMPLE [--body FILE] [--simulate] [--screenshot OUT.png]: the 3D
// fitting workspace with that garment (a pattern file or a built-in sample) on the avatar or
// the body file; --simulate drapes it; --screenshot writes the window once the garment is
// shown (draped, with --simulate) and exits.
// toile-studio --pattern PATTERN|SAMPLE [--screenshot OUT.png]: the pattern workspace on it.

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QApplication>

#include "studio/bars.hpp"
#include "studio/fitting_workspace.hpp"
#include "studio/main_window.hpp"
#include "studio/pattern_workspace.hpp"
#include "studio/screenshot.hpp"
#include "studio/theme.hpp"
#include "toile/avatar/avatar.hpp"

namespace {

const std::map<std::string, toile::studio::Tool> kTools{{"select", toile::studio::Tool::kSelect},
                                                        {"region", toile::studio::Tool::kRegion},
                                                        {"mesh", toile::studio::Tool::kMesh},
                                                        {"snap", toile::studio::Tool::kSnap},
                                                        {"pan", toile::studio::Tool::kPan}};

int usage(const char* message) {
  std::fprintf(stderr,
               "toile-studio: %s\nusage: toile-studio [DOC.xml] [--screenshot OUT.png] "
               "[--size WIDTHxHEIGHT] [--tool select|region|mesh|snap|pan]\n"
               "       toile-studio --drape PATTERN|SAMPLE [--body FILE] [--simulate] "
               "[--piece-fabric PIECE=PRESET]... [--screenshot OUT.png] [--size WIDTHxHEIGHT]\n"
               "       toile-studio --pattern PATTERN|SAMPLE [--screenshot OUT.png] "
               "[--size WIDTHxHEIGHT]\n",
               message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("toile-studio");
  QApplication::setOrganizationName("toile");
  toile::studio::theme::apply(app);

  std::string document, screenshot, drape, body, pattern;
  std::vector<std::pair<std::string, std::string>> piece_fabrics;
  bool simulate = false;
  std::optional<toile::studio::Tool> tool;
  int width = 1600, height = 1000;
  const QStringList args = QApplication::arguments();
  for (int i = 1; i < args.size(); ++i) {
    const QString a = args[i];
    if (a == "--screenshot" || a == "--size" || a == "--tool" || a == "--drape" || a == "--body" ||
        a == "--pattern" || a == "--piece-fabric") {
      if (i + 1 >= args.size()) return usage("missing value after an option");
      const QString v = args[++i];
      if (a == "--drape") {
        drape = v.toStdString();
      } else if (a == "--piece-fabric") {
        const qsizetype eq = v.indexOf('=');
        if (eq <= 0 || eq + 1 >= v.size()) return usage("--piece-fabric: expected PIECE=PRESET");
        piece_fabrics.emplace_back(v.left(eq).toStdString(), v.mid(eq + 1).toStdString());
      } else if (a == "--pattern") {
        pattern = v.toStdString();
      } else if (a == "--body") {
        body = v.toStdString();
      } else if (a == "--screenshot") {
        screenshot = v.toStdString();
      } else if (a == "--tool") {
        const auto t = kTools.find(v.toStdString());
        if (t == kTools.end()) return usage("--tool: expected select, region, mesh, snap or pan");
        tool = t->second;
      } else if (std::sscanf(v.toUtf8().constData(), "%dx%d", &width, &height) != 2 ||
                 width < 640 || height < 480 || width > 8000 || height > 8000) {
        return usage("--size: expected WIDTHxHEIGHT, at least 640x480");
      }
    } else if (a == "--simulate") {
      simulate = true;
    } else if (a == "--help" || a == "-h") {
      usage("the 2.5D mapping studio");
      return 0;
    } else if (a.startsWith("-")) {
      return usage(("unknown option " + a.toStdString()).c_str());
    } else if (document.empty()) {
      document = a.toStdString();
    } else {
      return usage("give at most one document");
    }
  }

  toile::studio::StudioOptions options;
  // A screenshot run is not a session the user recovers into.
  options.offer_recovery = screenshot.empty();
  options.modal_errors = screenshot.empty();
  if (drape.empty() && (simulate || !body.empty() || !piece_fabrics.empty()))
    return usage("--body, --simulate and --piece-fabric go with --drape");
  if (int(!drape.empty()) + int(!document.empty()) + int(!pattern.empty()) > 1)
    return usage("give one of a document, --drape and --pattern");
  toile::studio::MainWindow window(options);
  window.resize(width, height);
  // First, so that an error opening what is asked for ends the screenshot run.
  toile::studio::Screenshot* shot =
      screenshot.empty() ? nullptr : new toile::studio::Screenshot(&window, screenshot);
  if (!drape.empty()) {
    toile::studio::FittingWorkspace* fitting = window.fitting();
    window.set_workspace(toile::studio::Workspace::kFitting);
    if (shot) shot->when_garment_shown(simulate);
    fitting->open_garment(drape);
    for (const auto& [piece, preset] : piece_fabrics) fitting->set_piece_fabric(piece, preset);
    if (simulate) fitting->simulate();
    if (body.empty()) {
      fitting->set_avatar(std::string(toile::kDefaultAvatarSize));
    } else {
      fitting->load_body_file(body);
    }
    window.show();
    return app.exec();
  }
  if (!pattern.empty()) {
    window.set_workspace(toile::studio::Workspace::kPattern);
    if (!window.pattern()->open(pattern) && shot) return 1;
    window.show();
    if (shot) shot->after_show();
    return app.exec();
  }
  toile::studio::MappingWorkspace* mapping = window.mapping();
  if (shot) shot->when_mapped();
  if (!document.empty()) {
    mapping->open_document(document);
  } else {
    const auto& photos = mapping->style_bar()->photos();
    if (!photos.empty()) mapping->open_photo(photos.front());
  }
  if (tool) {
    // After the document: a new one starts with the region tool.
    QObject::connect(mapping, &toile::studio::MappingWorkspace::loaded, mapping,
                     [mapping, t = *tool] { mapping->set_tool(t); });
  }
  window.show();
  return app.exec();
}
