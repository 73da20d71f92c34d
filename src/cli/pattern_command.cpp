// `toile pattern`: inspect and convert garment patterns (.cloth, Toile's
// pattern JSON, GarmentCode JSON, DXF-AAMA/ASTM), and write the built-in
// sample garments.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "toile/error.hpp"
#include "toile/pattern/auto_sew.hpp"
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/dxf_aama.hpp"
#include "toile/pattern/pattern_file.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace toile::cli {
namespace {

// The file's kind by its extension; a .json file's content then tells Toile's
// pattern JSON from GarmentCode's.
enum class Format { kCloth, kJson, kDxf };

// `format` (cloth or json), when given, names an output's format whatever
// its name (standard output has none).
Format format_of(const std::string& path, const std::string& format = {}) {
  std::string ext = format.empty() ? fs::path(path).extension().string() : "." + format;
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".cloth") return Format::kCloth;
  if (ext == ".dxf") return Format::kDxf;
  if (ext == ".svg" && format.empty()) return Format::kJson;  // FreeSewing's, read only
  if (ext != ".json") {
    throw UsageError(path + ": unknown pattern format (use .cloth, .json, .dxf or FreeSewing .svg" +
                     (path == "-" ? std::string(", and --format for -") : std::string()) + ")");
  }
  return Format::kJson;
}

// "1.30:1".
std::string ratio_text(double ratio) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f:1", ratio);
  return text;
}

int run_info(const std::string& path, const std::string& size, double grid_cm, bool json) {
  format_of(path);  // an unknown extension is a usage error (exit code 2)
  PatternFile loaded = load_pattern_file(path);
  const std::vector<std::string> sizes = loaded.sizes;
  loaded.keep_size(size, path);
  const double h = loaded.cloth ? loaded.cloth->grid_cm : grid_cm;
  nlohmann::json out;
  out["file"] = path;
  out["grid_cm"] = h;
  out["sizes"] = sizes;
  out["size"] = loaded.pattern.garments.empty() ? "" : loaded.pattern.garments.front().size;
  out["notes"] = loaded.notes;
  out["garments"] = loaded.pattern.garments.size();
  out["pieces"] = nlohmann::json::array();
  out["seam_list"] = nlohmann::json::array();
  out["constraint_points"] = nlohmann::json::array();
  std::size_t particles = 0, springs = 0, seams = 0;
  for (std::size_t gi = 0; gi < loaded.pattern.garments.size(); ++gi) {
    const Garment& g = loaded.pattern.garments[gi];
    for (std::size_t pi = 0; pi < g.pieces.size(); ++pi) {
      const Piece& p = g.pieces[pi];
      const PieceMesh mesh =
          loaded.cloth
              ? build_piece_mesh(cloth_piece_nodes(loaded.cloth->garments[gi].pieces[pi], h), h)
              : discretize_piece(p, h);
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const Vec2& v : p.outline) {
        x0 = std::min(x0, v.x());
        x1 = std::max(x1, v.x());
        y0 = std::min(y0, v.y());
        y1 = std::max(y1, v.y());
      }
      out["pieces"].push_back({{"garment", g.name},
                               {"name", p.name},
                               {"width_cm", x1 - x0},
                               {"height_cm", y1 - y0},
                               {"area_cm2", outline_area(p.outline)},
                               {"particles", mesh.positions.size()},
                               {"springs", mesh.springs.size()},
                               {"triangles", mesh.triangles.size()},
                               {"notches", p.notches.size()},
                               {"quantity", p.quantity},
                               {"quantity_mirrored", p.quantity_mirrored},
                               {"material", p.material},
                               {"cut_on_sew_line", !p.cut_outline.empty()}});
      particles += mesh.positions.size();
      springs += mesh.springs.size();
    }
    for (const Seam& s : g.seams) {
      const SeamCheck c = check_seam(g, s);
      out["seam_list"].push_back({{"garment", g.name},
                                  {"name", s.name},
                                  {"a", s.a.piece},
                                  {"b", s.b.piece},
                                  {"length_a_cm", c.length_a_cm},
                                  {"length_b_cm", c.length_b_cm},
                                  {"mismatch_cm", c.mismatch_cm()},
                                  {"gather_ratio", c.gather_ratio()},
                                  {"gathered", c.gathered()}});
      ++seams;
    }
    for (const ConstraintPoint& c : g.constraints) {
      out["constraint_points"].push_back({{"garment", g.name},
                                          {"piece", c.piece},
                                          {"point_cm", {c.point_cm.x(), c.point_cm.y()}},
                                          {"landmark", c.landmark}});
    }
  }
  out["seams"] = seams;
  out["particles"] = particles;
  out["springs"] = springs;
  if (json) {
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %zu garment(s), grid %.3g cm, %zu particles, %zu springs\n", path.c_str(),
              loaded.pattern.garments.size(), h, particles, springs);
  if (!sizes.empty()) {
    std::string all;
    for (const std::string& s : sizes) all += " " + s;
    std::printf("sizes:%s (shown: %s)\n", all.c_str(), out["size"].get<std::string>().c_str());
  }
  for (const std::string& note : loaded.notes) std::printf("note: %s\n", note.c_str());
  std::printf("%-18s %-16s %9s %9s %10s %9s %8s\n", "garment", "piece", "width cm", "height cm",
              "area cm2", "particles", "springs");
  for (const auto& p : out["pieces"]) {
    std::printf("%-18s %-16s %9.1f %9.1f %10.0f %9zu %8zu\n",
                p["garment"].get<std::string>().c_str(), p["name"].get<std::string>().c_str(),
                p["width_cm"].get<double>(), p["height_cm"].get<double>(),
                p["area_cm2"].get<double>(), p["particles"].get<std::size_t>(),
                p["springs"].get<std::size_t>());
  }
  std::printf("%zu seam(s)\n", seams);
  for (const auto& s : out["seam_list"]) {
    std::printf("  %-40s %6.1f cm ~ %6.1f cm  mismatch %.2f cm%s\n",
                s["name"].get<std::string>().c_str(), s["length_a_cm"].get<double>(),
                s["length_b_cm"].get<double>(), s["mismatch_cm"].get<double>(),
                s["gathered"].get<bool>()
                    ? ("  gathered " + ratio_text(s["gather_ratio"].get<double>())).c_str()
                    : "");
  }
  std::printf("%zu constraint point(s)\n", out["constraint_points"].size());
  for (const auto& c : out["constraint_points"]) {
    std::printf("  %-16s (%.1f, %.1f) cm -> %s\n", c["piece"].get<std::string>().c_str(),
                c["point_cm"][0].get<double>(), c["point_cm"][1].get<double>(),
                c["landmark"].get<std::string>().c_str());
  }
  return 0;
}

void save_any(const Pattern& pattern, const fs::path& out, Format format, double grid_cm) {
  if (format == Format::kDxf) {
    std::vector<std::string> dropped;
    save_dxf_aama(pattern.garments, out, &dropped);
    for (const std::string& d : dropped) {
      std::fprintf(stderr, "not in DXF-AAMA, left out: %s\n", d.c_str());
    }
  } else if (format == Format::kCloth) {
    ClothFile f;
    f.grid_cm = grid_cm;
    for (const Garment& g : pattern.garments) {
      f.garments.push_back(garment_to_cloth(g, grid_cm));
      for (const ClothPiece& p : f.garments.back().pieces) {
        f.workspace_width = std::max(f.workspace_width, p.width);
        f.workspace_height = std::max(f.workspace_height, p.height);
      }
    }
    save_cloth(f, out);
  } else {
    save_pattern_json(pattern, out);
  }
}

int run_convert(const std::string& in, const std::string& out, const std::string& format,
                const std::string& size, double grid_cm) {
  // The readers have validated the garments; seams may differ in length on
  // purpose (gathers), which `info` reports.
  format_of(in);  // an unknown extension is a usage error (exit code 2)
  const Format out_format = format_of(out, format);
  PatternFile loaded = load_pattern_file(in);
  if (!size.empty()) loaded.keep_size(size, in);
  for (const std::string& note : loaded.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  const fs::path target = output_path(out);
  if (loaded.cloth && out_format == Format::kCloth) {
    save_cloth(*loaded.cloth, target);  // .cloth to .cloth: the file as it is
  } else {
    save_any(loaded.pattern, target, out_format, loaded.cloth ? loaded.cloth->grid_cm : grid_cm);
  }
  // With the pattern on standard output, the message goes to stderr.
  std::fprintf(out == "-" ? stderr : stdout, "wrote %s (%zu garment(s))\n", out.c_str(),
               loaded.pattern.garments.size());
  return 0;
}

int run_sew(const std::string& in, const std::string& out, const std::string& size,
            double min_confidence, double grid_cm) {
  format_of(in);
  const Format out_format = format_of(out);
  PatternFile loaded = load_pattern_file(in);
  loaded.keep_size(size, in);
  for (const std::string& note : loaded.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  Pattern sewn;
  FILE* report = out == "-" ? stderr : stdout;
  for (const Garment& g : loaded.pattern.garments) {
    const AutoSewing s = sew_automatically(g, min_confidence);
    std::fprintf(report, "%s: %zu seam(s) sewn, %zu left below confidence %.2f\n", g.name.c_str(),
                 s.chosen.size(), s.rejected.size(), min_confidence);
    for (const SeamProposal& p : s.chosen) {
      std::fprintf(report, "  sewn  %.2f  %-44s %s\n", p.confidence, p.seam.name.c_str(),
                   p.reason.c_str());
    }
    for (const SeamProposal& p : s.rejected) {
      std::fprintf(report, "  left  %.2f  %-44s %s\n", p.confidence, p.seam.name.c_str(),
                   p.reason.c_str());
    }
    sewn.garments.push_back(s.garment);
  }
  save_any(sewn, output_path(out), out_format, loaded.cloth ? loaded.cloth->grid_cm : grid_cm);
  return 0;
}

int run_samples(const std::string& dir, double grid_cm) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create " + dir + ": " + ec.message());
  for (const std::string& name : sample_garment_names()) {
    const Pattern p{{make_sample_garment(name)}};
    for (const char* ext : {".json", ".cloth"}) {
      const std::string path = (fs::path(dir) / (name + ext)).string();
      save_any(p, path, format_of(path), grid_cm);
      std::printf("wrote %s\n", path.c_str());
    }
  }
  return 0;
}

}  // namespace

Runner add_pattern_command(CLI::App& app) {
  struct Options {
    std::string file, out, format, size, dir = "data/garments";
    double grid_cm = 2.0, min_confidence = kDefaultMinSeamConfidence;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("pattern", "Inspect and convert garment patterns");
  cmd->require_subcommand(1);
  CLI::App* info = cmd->add_subcommand(
      "info", "Garments, pieces (size, area, particles, springs), seams and constraint points");
  info->add_option("file", o->file, ".cloth, Toile pattern JSON, GarmentCode JSON or DXF-AAMA")
      ->required();
  info->add_option("--grid-cm", o->grid_cm, "Grid spacing for the particle counts")
      ->check(CLI::Range(0.1, 50.0))
      ->capture_default_str();
  info->add_flag("--json", o->json, "JSON output for scripts");
  info->add_option("--size", o->size, "Size of a graded pattern (its sample size by default)");
  CLI::App* convert =
      cmd->add_subcommand("convert", ".cloth, pattern JSON, DXF-AAMA each way; GarmentCode -> any");
  convert->add_option("in", o->file, "Input pattern")->required();
  convert->add_option("out", o->out, "Output: .cloth, .json (Toile pattern JSON) or .dxf, or -")
      ->required();
  convert
      ->add_option("--format", o->format,
                   "Output format whatever its name: cloth, json or dxf (DXF-AAMA)")
      ->check(CLI::IsMember({"cloth", "json", "dxf"}));
  convert->add_option("--size", o->size, "Only this size of a graded pattern (all by default)");
  convert->add_option("--grid-cm", o->grid_cm, "Grid spacing when writing .cloth")
      ->check(CLI::Range(0.1, 50.0))
      ->capture_default_str();
  CLI::App* sew = cmd->add_subcommand(
      "sew", "Propose and sew the seams of a pattern that has none (DXF, FreeSewing)");
  sew->add_option("in", o->file, "Input pattern")->required();
  sew->add_option("out", o->out, "The sewn pattern: .json or .cloth, or -")->required();
  sew->add_option("--min-confidence", o->min_confidence,
                  "Confidence (0-1) a seam needs to be sewn; the others are listed")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sew->add_option("--size", o->size, "Size of a graded pattern (its sample size by default)");
  CLI::App* samples =
      cmd->add_subcommand("samples", "Write the built-in sample garments as .json and .cloth");
  samples->add_option("-o,--output", o->dir, "Folder")->capture_default_str();
  samples->add_option("--grid-cm", o->grid_cm, "Grid spacing of the .cloth files")
      ->check(CLI::Range(0.1, 50.0))
      ->capture_default_str();
  return [o, info, convert, sew, samples] {
    if (sew->parsed()) {
      return run_sew(o->file, o->out, o->size, o->min_confidence, o->grid_cm);
    }
    if (info->parsed()) return run_info(o->file, o->size, o->grid_cm, o->json);
    if (convert->parsed()) return run_convert(o->file, o->out, o->format, o->size, o->grid_cm);
    if (samples->parsed()) return run_samples(o->dir, o->grid_cm);
    return 2;
  };
}

}  // namespace toile::cli
