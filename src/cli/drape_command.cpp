// `toile drape`: dress a body (a body file or the built-in avatar) in a
// garment (a pattern file or a built-in sample) and write the result as
// glTF/OBJ, preview renders and a JSON report.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>

#include <opencv2/imgproc.hpp>

#include "cli/catalog_refs.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "toile/avatar/avatar.hpp"
#include "toile/drape/drape_output.hpp"
#include "toile/drape/fit_map.hpp"
#include "toile/drape/layers.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/sample_garments.hpp"
#include "toile/render/offscreen.hpp"

namespace fs = std::filesystem;

namespace toile::cli {
namespace {

// A legend along the bottom of a fit-map view: the colour ramp from
// compression to stretch, labelled in percent.
void draw_fit_map_legend(cv::Mat& bgr) {
  const int w = bgr.cols, h = bgr.rows;
  const int bar_w = w / 2, bar_h = std::max(8, h / 64);
  const int x0 = (w - bar_w) / 2, y0 = h - 3 * bar_h;
  for (int x = 0; x < bar_w; ++x) {
    const double strain = kFitMapFullScale * (2.0 * x / (bar_w - 1) - 1.0);
    const Eigen::Vector3f c = fit_map_colour(strain, kFitMapFullScale);
    const cv::Scalar colour(render::encode_srgb8(c.z()), render::encode_srgb8(c.y()),
                            render::encode_srgb8(c.x()));
    cv::line(bgr, {x0 + x, y0}, {x0 + x, y0 + bar_h}, colour);
  }
  const double font = std::max(0.35, h / 1600.0);
  const int thickness = std::max(1, h / 800);
  const auto label = [&](const std::string& text, int x) {
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, thickness, &baseline);
    cv::putText(bgr, text, {x - size.width / 2, y0 - bar_h / 2}, cv::FONT_HERSHEY_SIMPLEX, font,
                cv::Scalar(235, 235, 235), thickness, cv::LINE_AA);
  };
  const int percent = static_cast<int>(std::lround(100 * kFitMapFullScale));
  label("-" + std::to_string(percent) + "% (compressed)", x0);
  label("0", x0 + bar_w / 2);
  label("+" + std::to_string(percent) + "% (stretched)", x0 + bar_w);
}

// Front, back, left, right and three-quarter views of the dressed body; as
// a fit map, each garment coloured by its strain, with a legend.
void write_renders(const fs::path& dir, const DrapeBody& body,
                   const std::vector<const ClothModel*>& cloths, int size, bool fit_map,
                   std::FILE* messages) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create " + dir.string() + ": " + ec.message());
  const NamedMesh body_named = body_mesh(body);
  render::Scene scene;
  scene.meshes = {scene_mesh(body_named)};
  Eigen::AlignedBox3d box = mesh_bounds(body_named.mesh);
  std::vector<std::vector<int>> particle_of_vertex;
  const std::vector<NamedMesh> garments = garment_meshes(cloths, &particle_of_vertex);
  for (std::size_t i = 0; i < garments.size(); ++i) {
    scene.meshes.push_back(scene_mesh(garments[i]));
    box.extend(mesh_bounds(garments[i].mesh));
    if (fit_map) {
      paint_fit_map(scene.meshes.back(), particle_strain(*cloths[i]), particle_of_vertex[i]);
    }
  }
  render::OffscreenRenderer renderer;
  renderer.set_scene(scene);
  for (const render::View view : render::all_views) {
    const render::RenderImage image =
        renderer.render(render::view_camera(box, view, 1.0), size, size);
    const cv::Mat rgba(image.height, image.width, CV_8UC4,
                       const_cast<std::uint8_t*>(image.rgba.data()));
    cv::Mat bgr;
    cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
    if (fit_map) draw_fit_map_legend(bgr);
    const fs::path file = dir / (std::string(render::view_name(view)) + ".png");
    save_image(file, bgr);
    if (messages != nullptr) std::fprintf(messages, "wrote %s\n", file.c_str());
  }
}

// One garment of the run as the command line names it: --pattern,
// --garment and --fabric, or one --layer.
struct LayerSpec {
  std::string pattern;  ///< empty: a built-in sample
  std::string garment, fabric;
};

// --layer FILE[:GARMENT][@FABRIC]: FILE a pattern file or style:NAME, or
// `sample` for the built-in samples (GARMENT then names one). A FILE that
// exists is taken whole, so a file name may hold ':' or '@'.
LayerSpec parse_layer(const std::string& text) {
  if (fs::exists(text)) return {text, "", ""};
  LayerSpec spec;
  std::string rest = text;
  if (const std::size_t at = rest.rfind('@'); at != std::string::npos) {
    spec.fabric = rest.substr(at + 1);
    rest.resize(at);
  }
  const std::size_t colon = rest.rfind(':');
  const bool style_name_only = rest.starts_with("style:") && colon == 5;
  if (colon != std::string::npos && !style_name_only && !fs::exists(rest)) {
    spec.garment = rest.substr(colon + 1);
    rest.resize(colon);
  }
  if (rest == "sample") rest.clear();
  if ((rest.empty() && spec.garment.empty()) ||
      (text.find('@') != std::string::npos && spec.fabric.empty())) {
    throw UsageError("--layer: expected FILE[:GARMENT][@FABRIC] or sample:NAME[@FABRIC], got '" +
                     text + "'");
  }
  spec.pattern = rest;
  return spec;
}

// The garment to drape: by name from a pattern file (the first without a
// name), or a built-in sample drafted to the body's measurements.
Garment choose_garment(const LayerSpec& spec, const std::string& size, CatalogRefs& refs,
                       const DrapeBody& body, std::vector<std::string>& notes) {
  if (spec.pattern.empty()) {
    const Measurements m = body_measurements(body);
    char line[200];
    std::snprintf(line, sizeof line,
                  "drafted the sample to the body: bust %.0f, waist %.0f, hips %.0f cm", m.bust,
                  m.waist, m.hip);
    notes.push_back(line);
    return make_sample_garment(
        spec.garment.empty() ? std::string(kDefaultDrapeGarment) : spec.garment, m);
  }
  const std::string path = refs.file(spec.pattern, catalog::Kind::kStyle);
  PatternFile file = load_pattern_file(path);
  const std::size_t sizes = file.sizes.size();
  file.keep_size(size, path);
  for (const std::string& note : file.notes) notes.push_back(note);
  if (sizes > 1 && size.empty()) {
    notes.push_back(spec.pattern + ": draped its size " + file.sizes.front() + " of " +
                    std::to_string(sizes) + " (pick another with --size)");
  }
  std::vector<Garment>& garments = file.pattern.garments;
  if (spec.garment.empty()) {
    if (garments.size() > 1) {
      notes.push_back(spec.pattern + " has " + std::to_string(garments.size()) +
                      " garments; draped the first, '" + garments[0].name +
                      "' (pick one with --garment)");
    }
    return garments.at(0);
  }
  for (Garment& g : garments) {
    if (g.name == spec.garment) return g;
  }
  throw InputError(spec.pattern + ": no garment named '" + spec.garment + "'");
}

// A garment of the run, chosen, with its fabrics.
struct WornLayer {
  Garment garment;
  std::string fabric;
  std::map<std::string, std::string> piece_fabric_names;
  DrapeSettings settings;
};

// --piece-fabric's PIECE=FABRIC, or LAYER.PIECE=FABRIC with layers (LAYER
// a layer's number, 1 the innermost, or its garment's name), onto the
// layers' settings.
void assign_piece_fabrics(const std::vector<std::string>& assignments, bool layered,
                          CatalogRefs& refs, std::vector<WornLayer>& layers) {
  for (const std::string& assignment : assignments) {
    const std::size_t eq = assignment.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == assignment.size()) {
      throw UsageError(std::string("--piece-fabric: expected ") +
                       (layered ? "LAYER.PIECE" : "PIECE") + "=FABRIC, got '" + assignment + "'");
    }
    std::string piece = assignment.substr(0, eq);
    const std::string name = assignment.substr(eq + 1);
    WornLayer* layer = &layers.front();
    if (layered) {
      const std::size_t dot = piece.find('.');
      if (dot == 0 || dot == std::string::npos || dot + 1 == piece.size()) {
        throw UsageError("--piece-fabric: with --layer, expected LAYER.PIECE=FABRIC, got '" +
                         assignment + "'");
      }
      const std::string which = piece.substr(0, dot);
      piece = piece.substr(dot + 1);
      const auto named = std::find_if(layers.begin(), layers.end(),
                                      [&](const WornLayer& l) { return l.garment.name == which; });
      const bool number = !which.empty() && std::all_of(which.begin(), which.end(), ::isdigit);
      const std::size_t index = number ? std::stoul(which) : 0;
      if (named != layers.end()) {
        layer = &*named;
      } else if (number && index >= 1 && index <= layers.size()) {
        layer = &layers[index - 1];
      } else {
        throw UsageError("--piece-fabric: no layer '" + which + "' (a number from 1 to " +
                         std::to_string(layers.size()) + ", or a layer's garment name)");
      }
    }
    layer->settings.piece_fabrics[piece] = refs.drape_fabric(name);
    layer->piece_fabric_names[piece] = name;
  }
}

// The report of one garment, with what the command line chose for it.
nlohmann::json layer_report_json(const WornLayer& layer, const DrapeReport& report) {
  nlohmann::json j = drape_report_json(report);
  j["garment"] = layer.garment.name;
  j["fabric"] = layer.fabric;
  if (!layer.piece_fabric_names.empty()) j["piece_fabrics"] = layer.piece_fabric_names;
  return j;
}

// A progress line on a terminal, redrawn at most ten times a second.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(fileno(stderr))) {}
  ~ProgressLine() {
    if (shown_) std::fputc('\n', stderr);
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  void update(const DrapeProgress& p) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r%-8.*s step %5d  seam gap %7.2f mm  max speed %6.3f m/s ",
                 static_cast<int>(p.phase.size()), p.phase.data(), p.step, 1e3 * p.seam_gap,
                 p.max_speed);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

namespace {

// The run's garments: its --layer options, inner first, or the one of
// --pattern, --garment and --fabric; each with its fabric and settings.
std::vector<WornLayer> choose_layers(const DrapeJob& job, const DrapeSettings& settings,
                                     CatalogRefs& refs, const DrapeBody& body,
                                     std::vector<std::string>& notes) {
  std::vector<LayerSpec> specs;
  for (const std::string& text : job.layers) specs.push_back(parse_layer(text));
  if (specs.empty()) specs.push_back({job.pattern, job.garment, job.fabric});
  std::vector<WornLayer> layers;
  for (const LayerSpec& spec : specs) {
    WornLayer layer;
    layer.garment = choose_garment(spec, job.size, refs, body, notes);
    layer.fabric = !spec.fabric.empty()            ? spec.fabric
                   : !layer.garment.fabric.empty() ? layer.garment.fabric
                                                   : std::string("cotton_shirting");
    layer.settings = settings;
    layer.settings.fabric = refs.drape_fabric(layer.fabric);
    layers.push_back(std::move(layer));
  }
  assign_piece_fabrics(job.piece_fabrics, !job.layers.empty(), refs, layers);
  return layers;
}

void print_summary(const std::vector<WornLayer>& layers, const std::vector<DrapeResult>& results,
                   const DrapeBody& body, std::FILE* messages) {
  for (std::size_t i = 0; i < results.size(); ++i) {
    const DrapeReport& report = results[i].report;
    const std::string layer =
        results.size() > 1 ? "layer " + std::to_string(i + 1) + ": " : std::string();
    for (const std::string& n : report.notes) {
      std::fprintf(messages, "note: %s%s\n", layer.c_str(), n.c_str());
    }
    std::fprintf(
        messages,
        "%sdraped %s on %s: %d particles, %d body triangles, %.2f s (sewing %.2f s, settling %.2f "
        "s), seam gap %.2f mm, %d particles inside the body, strain p99 %.3f; verdict %s\n",
        layer.c_str(), layers[i].garment.name.c_str(), body.source.c_str(), report.particles,
        report.body_triangles, report.seconds_total, report.seconds_sewing, report.seconds_settle,
        report.seam_gap_max_mm, report.penetrating_particles, report.strain_p99,
        std::string(verdict_name(report)).c_str());
    if (i > 0) {
      std::fprintf(
          messages, "%s%d pairs of triangles cross the layers beneath, %d particles under them\n",
          layer.c_str(), report.crossings_with_layers_below, report.particles_under_layers_below);
    }
    if (report.quality.self_intersections > 0) {
      std::fprintf(messages,
                   "note: %s%d pairs of the garment's triangles pass through each other (reported, "
                   "not judged; --self-collision keeps a cloth that has come free of itself "
                   "so)\n",
                   layer.c_str(), report.quality.self_intersections);
    }
  }
}

}  // namespace

int run_drape(const DrapeJob& job) {
  if (!job.body.empty() && !job.avatar.empty()) {
    throw UsageError("give either --body or --avatar, not both");
  }
  if (!job.layers.empty() &&
      (!job.pattern.empty() || !job.garment.empty() || !job.fabric.empty())) {
    throw UsageError(
        "give either --layer (FILE[:GARMENT][@FABRIC], repeated) or --pattern, --garment and "
        "--fabric, not both");
  }
  const bool to_stdout = refuse_two_standard_outputs(
      {{"-o", &job.glb}, {"--obj", &job.obj}, {"--report", &job.report}});
  refuse_other_extension("-o", job.glb, ".glb", "a glTF binary (PNG views: --renders; OBJ: --obj)");
  refuse_other_extension("--obj", job.obj, ".obj", "a Wavefront OBJ");
  refuse_standard_output_folder("--renders", job.renders);
  refuse_standard_output_folder("--fit-map", job.fit_map);
  // With an output on standard output, the messages go to stderr.
  std::FILE* const messages = job.quiet ? nullptr : to_stdout ? stderr : stdout;
  DrapeSettings settings;
  settings.grid_cm = job.grid_cm;
  settings.collider.use_octree = !job.no_octree;
  settings.placement.mode = job.placement;
  settings.solver.integrator = job.integrator;
  settings.solver.self_collision_thickness = 1e-3 * job.self_collision_mm;
  settings.stop_after = job.stop_after;

  const DrapeBody body =
      job.body.empty()
          ? avatar_body(job.avatar.empty() ? kDefaultAvatarSize : job.avatar)
          : load_body(job.body, job.import_options,
                      job.landmarks.empty() ? std::nullopt : std::optional<fs::path>(job.landmarks),
                      job.facing);
  std::vector<std::string> notes;
  CatalogRefs refs(job.catalog);
  const std::vector<WornLayer> layers = choose_layers(job, settings, refs, body, notes);

  std::vector<DrapeResult> results;
  {
    ProgressLine line(!job.quiet);
    std::vector<GarmentLayer> garments;
    for (const WornLayer& layer : layers) {
      garments.push_back({layer.garment, layer.settings});
      garments.back().settings.on_progress = [&](const DrapeProgress& p) { line.update(p); };
    }
    results = drape_layers(garments, body);
  }
  results.front().report.notes.insert(results.front().report.notes.begin(), notes.begin(),
                                      notes.end());
  std::vector<const ClothModel*> cloths;
  for (const DrapeResult& r : results) cloths.push_back(&r.cloth);

  if (!job.glb.empty()) write_drape_glb(output_path(job.glb), body, cloths);
  if (!job.obj.empty()) write_drape_obj(output_path(job.obj), body, cloths);
  if (!job.renders.empty())
    write_renders(job.renders, body, cloths, job.render_size, false, messages);
  if (!job.fit_map.empty())
    write_renders(job.fit_map, body, cloths, job.render_size, true, messages);
  const bool failed = std::any_of(results.begin(), results.end(), [](const DrapeResult& r) {
    return r.report.verdict && !r.report.verdict->ok;
  });
  if (!job.report.empty()) {
    nlohmann::json j;
    if (job.layers.empty()) {
      j = layer_report_json(layers.front(), results.front().report);
    } else {
      j["verdict"] = failed ? "failed" : verdict_name(results.back().report);
      j["layers"] = nlohmann::json::array();
      double seconds = 0.0;
      for (std::size_t i = 0; i < results.size(); ++i) {
        j["layers"].push_back(layer_report_json(layers[i], results[i].report));
        seconds += results[i].report.seconds_total;
      }
      j["seconds_total"] = seconds;
    }
    j["body"] = body.source;
    j["grid_cm"] = job.grid_cm;
    write_file_atomically(output_path(job.report), j.dump(2) + "\n");
  }
  if (messages != nullptr) {
    print_summary(layers, results, body, messages);
    for (const std::string* out : {&job.glb, &job.obj, &job.report}) {
      if (!out->empty() && *out != "-") std::fprintf(messages, "wrote %s\n", out->c_str());
    }
  }
  const DrapeReport& last = results.back().report;
  if (!last.sewn && job.stop_after == DrapeStage::kSewn) {
    std::fprintf(stderr, "toile: the seams did not close (largest gap %.2f mm)\n",
                 last.seam_gap_max_mm);
    return kExitQualityFailed;
  }
  if (failed) {
    std::fprintf(stderr, "toile: the drape failed its quality checks:\n");
    for (std::size_t i = 0; i < results.size(); ++i) {
      const DrapeReport& r = results[i].report;
      if (!r.verdict || r.verdict->ok) continue;
      const std::string layer =
          results.size() > 1 ? "layer " + std::to_string(i + 1) + ": " : std::string();
      for (const std::string& why : r.verdict->reasons) {
        std::fprintf(stderr, "toile:   %s%s\n", layer.c_str(), why.c_str());
      }
    }
    return kExitQualityFailed;
  }
  return 0;
}

Runner add_drape_command(CLI::App& app) {
  auto job = std::make_shared<DrapeJob>();
  CLI::App* cmd = app.add_subcommand(
      "drape", "Sew a garment and drape it on a body (the built-in avatar and sample by default)");
  cmd->add_option("--body", job->body, "Body mesh (OBJ, glTF/GLB, FBX, PLY, STL, DAE)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--avatar", job->avatar,
                  "Built-in avatar size (" + std::string(kDefaultAvatarSize) + " by default)");
  const std::map<std::string, LengthUnit> units{{"auto", LengthUnit::kAuto},
                                                {"m", LengthUnit::kMetre},
                                                {"cm", LengthUnit::kCentimetre},
                                                {"mm", LengthUnit::kMillimetre}};
  cmd->add_option("--units", job->import_options.unit, "Body file units: auto, m, cm, mm")
      ->transform(CLI::CheckedTransformer(units).description(""))
      ->default_str("auto");
  const std::map<std::string, UpAxis> axes{
      {"auto", UpAxis::kAuto}, {"x", UpAxis::kX}, {"y", UpAxis::kY}, {"z", UpAxis::kZ}};
  cmd->add_option("--up", job->import_options.up,
                  "Body file up axis: auto (found from the body: its height, its feet), x, y, z")
      ->transform(CLI::CheckedTransformer(axes).description(""))
      ->default_str("auto");
  const std::map<std::string, Facing> facings{{"auto", Facing::kAuto}, {"file", Facing::kAsFile}};
  cmd->add_option("--facing", job->facing,
                  "Body's front: auto (where its feet point), or file (as the file has it)")
      ->transform(CLI::CheckedTransformer(facings).description(""))
      ->default_str("auto");
  cmd->add_option("--landmarks", job->landmarks,
                  "Landmark side file: landmarks that replace the found ones, or that the body "
                  "lacks")
      ->check(CLI::ExistingFile);
  cmd->add_option("--pattern", job->pattern, "Pattern file (.cloth, .json or .dxf), or style:NAME")
      ->check(existing_file_or_item_ref());
  cmd->add_option("--size", job->size,
                  "Size of a graded pattern (a DXF-AAMA file's sizes; its sample size by "
                  "default)");
  cmd->add_option("--garment", job->garment,
                  "Garment by name: in --pattern, or a built-in sample (" +
                      std::string(kDefaultDrapeGarment) + " by default)");
  cmd->add_option("--fabric", job->fabric,
                  "Fabric preset, or fabric:NAME from the catalog (the garment's, or "
                  "cotton_shirting)");
  cmd->add_option("--layer", job->layers,
                  "A garment worn over the ones before, FILE[:GARMENT][@FABRIC] (FILE a pattern "
                  "file or style:NAME; sample:NAME a built-in sample), repeatable, inner first; "
                  "in place of --pattern, --garment and --fabric");
  cmd->add_option("--piece-fabric", job->piece_fabrics,
                  "A piece's own fabric, PIECE=FABRIC (a preset or fabric:NAME; with --layer "
                  "LAYER.PIECE=FABRIC, LAYER a number from 1, the innermost, or a garment's "
                  "name), repeatable; the other pieces wear their garment's fabric");
  add_catalog_option(*cmd, job->catalog);
  cmd->add_option("--grid", job->grid_cm, "Particle spacing (cm)")
      ->check(finite_range(0.25, 10.0))
      ->capture_default_str();
  const std::map<std::string, PlacementMode> placements{{"pattern", PlacementMode::kPattern},
                                                        {"auto", PlacementMode::kAuto}};
  cmd->add_option("--placement", job->placement,
                  "pattern: a pattern's own 3D placement, carried from the body it was made "
                  "for; auto: arrange by the body's landmarks (pieces with no arrangement "
                  "from their names)")
      ->transform(CLI::CheckedTransformer(placements).description(""))
      ->default_str("pattern");
  const std::map<std::string, Integrator> solvers{{"xpbd", Integrator::kXpbd},
                                                  {"explicit", Integrator::kExplicit}};
  cmd->add_option("--solver", job->integrator, "xpbd, or the paper's explicit integrator")
      ->transform(CLI::CheckedTransformer(solvers).description(""))
      ->default_str("xpbd");
  cmd->add_option("--self-collision", job->self_collision_mm,
                  "Distance the cloth keeps from itself (mm; 0: it may pass through itself)")
      ->check(finite_range(0.0, 20.0))
      ->capture_default_str();
  const std::map<std::string, DrapeStage> stages{{"arranged", DrapeStage::kArranged},
                                                 {"sewn", DrapeStage::kSewn},
                                                 {"draped", DrapeStage::kDraped}};
  cmd->add_option("--stop-after", job->stop_after,
                  "What to write: the garment arranged, sewn (not merged) or draped")
      ->transform(CLI::CheckedTransformer(stages).description(""))
      ->default_str("draped");
  cmd->add_flag("--no-octree", job->no_octree,
                "Test every body triangle (the brute-force reference)");
  cmd->add_option("-o,--output", job->glb,
                  "glTF binary of the dressed body (- for standard output)")
      ->capture_default_str();
  cmd->add_option("--obj", job->obj,
                  "OBJ of the dressed body (objects body and garment; - for standard output)");
  cmd->add_option("--renders", job->renders, "Folder for front/back/left/right/three-quarter PNGs");
  cmd->add_option("--fit-map", job->fit_map,
                  "Folder for the same views with the garment coloured by strain (±10%)");
  cmd->add_option("--render-size", job->render_size, "Render width and height (px)")
      ->check(CLI::Range(16, render::max_render_size))
      ->capture_default_str();
  cmd->add_option("--report", job->report, "JSON report of the run (- for standard output)");
  cmd->add_flag("-q,--quiet", job->quiet, "No progress line or summary");
  return [job] { return run_drape(*job); };
}

}  // namespace toile::cli
