// `toile demo`: the main jobs on built-in defaults. Draws the sample photo
// and maps each procedural fabric onto its dress; then drapes the built-in
// dress on the built-in avatar (glTF, renders, fit map, report). Everything goes to
// one folder.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/commands.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/mapper.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;

namespace toile::cli {
namespace {

int run_demo(const std::string& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw OutputError("cannot create " + out_dir + ": " + ec.message());
  const fs::path dir(out_dir);

  SampleScene scene = make_sample_scene("plaid");
  save_image(dir / scene.document.photo_href, scene.photo);
  save_mapping_document(scene.document, dir / "sample.xml");
  std::printf("wrote %s and %s\n", (dir / scene.document.photo_href).c_str(),
              (dir / "sample.xml").c_str());

  Mapper mapper(scene.photo);
  for (const std::string& name : procedural_fabric_names()) {
    scene.document.fabrics[0].procedural = name;
    const FabricSet fabrics = load_fabrics(scene.document, dir);
    const auto t0 = std::chrono::steady_clock::now();
    const cv::Mat result = mapper.render(scene.document.regions, fabrics);
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const fs::path out = dir / ("mapped-" + name + ".png");
    save_image(out, result);
    std::printf("wrote %s (%s, mapped in %.1f ms)\n", out.c_str(), name.c_str(), ms);
  }

  DrapeJob drape;
  drape.glb = (dir / "drape.glb").string();
  drape.renders = (dir / "drape").string();
  drape.fit_map = (dir / "drape-fit").string();
  drape.report = (dir / "drape-report.json").string();
  return run_drape(drape);
}

}  // namespace

Runner add_demo_command(CLI::App& app) {
  auto out = std::make_shared<std::string>("out/demo");
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Map the built-in fabrics onto the built-in sample photo, and drape the built-in dress on "
      "the built-in avatar");
  cmd->add_option("-o,--output", *out, "Output folder")->capture_default_str();
  return [out] { return run_demo(*out); };
}

}  // namespace toile::cli
