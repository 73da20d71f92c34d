// The drape gallery (issue 15): every public dataset pattern in
// ../shared/data/patterns (GarmentCode, Garment-Pattern-Generator) and the
// four built-in samples (drafted to each body), draped with the default
// settings on the built-in avatar and on every body in ../shared/data/bodies.
// Writes, into the folder given (docs by default):
//   images/gallery/<body>.jpg   a contact sheet per body: the three-quarter
//                               view of each drape, framed green when its
//                               verdict is ok, red when it failed, grey when
//                               it could not be draped
//   gallery.md                  the sheets and a table of every drape's
//                               verdict, strain, self-crossings and reasons
// `make gallery` runs it from the release build. It exits 0 when it wrote
// everything, whatever the verdicts say: the page is the result.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mesh/triangle_mesh.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/render/camera.hpp"
#include "toile/render/offscreen.hpp"

namespace fs = std::filesystem;
using namespace toile;

namespace {

constexpr int kTile = 260;  // px, one drape's view
constexpr int kColumns = 5;
constexpr int kCaption = 44;  // px under each view

struct Entry {
  std::string garment, verdict;  // verdict: "ok", "failed", "error"
  double p99 = 0, max = 0, seconds = 0;
  int self_crossings = -1;  // crossing triangle pairs of the drape; -1 when not draped
  std::vector<std::string> reasons;
  cv::Mat view;
};

// The garments: the samples (by name, drafted per body) and every pattern
// file of the datasets, sorted by path.
std::vector<fs::path> dataset_patterns(const fs::path& shared) {
  std::vector<fs::path> files;
  for (const char* dir : {"garmentcode", "garment_pattern_generator"}) {
    const fs::path root = shared / "patterns" / dir;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().extension() == ".json" &&
          e.path().filename().string().find("template") == std::string::npos)
        files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

cv::Mat render_three_quarter(const DrapeBody& body, const ClothModel& cloth) {
  const NamedMesh body_named = body_mesh(body);
  const NamedMesh garment_named = garment_mesh(cloth);
  render::Scene scene;
  scene.meshes = {scene_mesh(body_named), scene_mesh(garment_named)};
  Eigen::AlignedBox3d box = mesh_bounds(body_named.mesh);
  box.extend(mesh_bounds(garment_named.mesh));
  static render::OffscreenRenderer renderer;
  renderer.set_scene(scene);
  const render::RenderImage image =
      renderer.render(render::view_camera(box, render::View::three_quarter, 1.0), kTile, kTile);
  const cv::Mat rgba(image.height, image.width, CV_8UC4,
                     const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

Entry drape_one(const std::string& name, const Garment& garment, const DrapeBody& body) {
  Entry e;
  e.garment = name;
  const auto start = std::chrono::steady_clock::now();
  try {
    const DrapeResult r = drape(garment, body, {});
    e.verdict = r.report.verdict && r.report.verdict->ok ? "ok" : "failed";
    if (r.report.verdict) e.reasons = r.report.verdict->reasons;
    e.p99 = r.report.strain_p99;
    e.max = r.report.strain_max;
    if (r.report.quality.measured) e.self_crossings = r.report.quality.self_intersections;
    e.view = render_three_quarter(body, r.cloth);
  } catch (const std::runtime_error& error) {
    e.verdict = "error";
    e.reasons = {error.what()};
    e.view = cv::Mat(kTile, kTile, CV_8UC3, cv::Scalar(90, 90, 90));
  }
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

cv::Mat contact_sheet(const std::vector<Entry>& entries) {
  const int rows = (static_cast<int>(entries.size()) + kColumns - 1) / kColumns;
  cv::Mat sheet(rows * (kTile + kCaption), kColumns * kTile, CV_8UC3, cv::Scalar(40, 40, 40));
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    const int x = static_cast<int>(k % kColumns) * kTile;
    const int y = static_cast<int>(k / kColumns) * (kTile + kCaption);
    e.view.copyTo(sheet(cv::Rect(x, y, kTile, kTile)));
    const cv::Scalar frame = e.verdict == "ok"       ? cv::Scalar(60, 170, 60)
                             : e.verdict == "failed" ? cv::Scalar(50, 50, 210)
                                                     : cv::Scalar(150, 150, 150);
    cv::rectangle(sheet, cv::Rect(x + 2, y + 2, kTile - 4, kTile + kCaption - 4), frame, 4);
    cv::putText(sheet, e.garment.substr(0, 30), {x + 10, y + kTile + 16}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
    char line[96];
    std::snprintf(line, sizeof line, "%s  p99 %.3f  max %.2f", e.verdict.c_str(), e.p99, e.max);
    cv::putText(sheet, line, {x + 10, y + kTile + 36}, cv::FONT_HERSHEY_SIMPLEX, 0.45, frame, 1,
                cv::LINE_AA);
  }
  return sheet;
}

std::string markdown_cell(std::string text) {
  std::replace(text.begin(), text.end(), '|', '/');
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path out = argc > 1 ? fs::path(argv[1]) : fs::path(TOILE_SOURCE_DIR) / "docs";
  const fs::path shared = TOILE_SHARED_DATA;
  try {
    std::vector<std::pair<std::string, DrapeBody>> bodies;
    bodies.emplace_back("avatar", avatar_body(kDefaultAvatarSize));
    std::vector<fs::path> body_files;
    if (fs::exists(shared / "bodies"))
      for (const auto& e : fs::directory_iterator(shared / "bodies"))
        if (e.path().extension() == ".obj") body_files.push_back(e.path());
    std::sort(body_files.begin(), body_files.end());
    for (const fs::path& f : body_files) bodies.emplace_back(f.stem().string(), load_body(f));

    std::vector<std::pair<std::string, Garment>> patterns;
    for (const fs::path& f : dataset_patterns(shared))
      patterns.emplace_back(f.stem().string(), load_pattern_file(f).pattern.garments.front());

    fs::create_directories(out / "images" / "gallery");
    std::ostringstream md;
    md << "# Drape gallery\n\n"
       << "Every pattern of the public datasets in `../shared/data/patterns` (GarmentCode, "
          "Garment-Pattern-Generator) and the four built-in samples (drafted to each body), "
          "draped with the default settings (2 cm grid) on the built-in avatar and every body "
          "in `../shared/data/bodies`, written by `make gallery` (`bench/gallery.cpp`). Each "
          "view is framed by its verdict (`docs/formats/drape-report.md`): green ok, red "
          "failed, grey not draped. Self-crossings: pairs of the draped cloth's triangles that "
          "pass through each other (`quality.self_intersections`; not judged yet: the "
          "self-collision is off by default, `--self-collision`).\n\n";
    int ok = 0, total = 0;
    std::ostringstream tables;
    for (const auto& [body_name, body] : bodies) {
      std::vector<Entry> entries;
      for (const std::string& s : sample_garment_names()) {
        entries.push_back(drape_one(s, make_sample_garment(s, body_measurements(body)), body));
        std::fprintf(stderr, "%s %s: %s\n", body_name.c_str(), s.c_str(),
                     entries.back().verdict.c_str());
      }
      for (const auto& [name, garment] : patterns) {
        entries.push_back(drape_one(name, garment, body));
        std::fprintf(stderr, "%s %s: %s\n", body_name.c_str(), name.c_str(),
                     entries.back().verdict.c_str());
      }
      const fs::path sheet = out / "images" / "gallery" / (body_name + ".jpg");
      save_image(sheet, contact_sheet(entries), 85);
      int body_ok = 0;
      for (const Entry& e : entries) body_ok += e.verdict == "ok";
      ok += body_ok;
      total += static_cast<int>(entries.size());
      tables << "## " << body_name << " (" << body_ok << " of " << entries.size() << " ok)\n\n"
             << "![" << body_name << "](images/gallery/" << body_name << ".jpg)\n\n"
             << "| garment | verdict | strain p99 | strain max | self-crossings | s | reasons |\n"
             << "|---|---|---|---|---|---|---|\n";
      for (const Entry& e : entries) {
        std::string reasons;
        for (const std::string& r : e.reasons) reasons += (reasons.empty() ? "" : "; ") + r;
        char numbers[96];
        const std::string crossings = e.self_crossings < 0 ? "–" : std::to_string(e.self_crossings);
        std::snprintf(numbers, sizeof numbers, "%.3f | %.2f | %s | %.1f", e.p99, e.max,
                      crossings.c_str(), e.seconds);
        tables << "| " << e.garment << " | " << e.verdict << " | " << numbers << " | "
               << markdown_cell(reasons) << " |\n";
      }
      tables << "\n";
    }
    md << "**" << ok << " of " << total << " drapes ok.**\n\n" << tables.str();
    write_file_atomically(out / "gallery.md", md.str());
    std::printf("wrote %s: %d of %d drapes ok\n", (out / "gallery.md").c_str(), ok, total);
    return 0;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "gallery: %s\n", e.what());
    return 1;
  }
}
