// `toile map`: renders a mapping document, or maps one region given on the
// command line.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/catalog_refs.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/mapping/mapper.hpp"

namespace fs = std::filesystem;

namespace toile::cli {
namespace {

struct MapOptions {
  std::string document;
  std::string output;
  std::string format;  ///< the image format when -o has no extension (PNG by default)
  std::string report;
  // One region without a document.
  std::string photo, fabric, region, mesh = "4x4", shading = "ratio", save_doc;
  std::string method = "two-pass", interpolation = "monotone-cubic";
  float strength = 1.0f, gloss = 0.0f, feather = 0.8f;
  std::optional<double> px_per_cm, px_per_repeat, fabric_ppcm;
  double rotation = 0.0;
  std::string catalog;
};

Polygon parse_region(const std::string& text) {
  Polygon poly;
  std::size_t pos = 0;
  while ((pos = text.find_first_not_of(' ', pos)) != std::string::npos) {
    const std::size_t end = std::min(text.find(' ', pos), text.size());
    const std::string item = text.substr(pos, end - pos);
    float x = 0, y = 0;
    char tail = 0;
    if (std::sscanf(item.c_str(), "%f,%f%c", &x, &y, &tail) != 2 || !std::isfinite(x) ||
        !std::isfinite(y)) {
      throw UsageError("--region: point " + std::to_string(poly.size() + 1) +
                       " is not of the form x,y: '" + item + "'");
    }
    poly.emplace_back(x, y);
    pos = end;
  }
  if (poly.size() < 3) throw UsageError("--region needs at least 3 points \"x,y x,y x,y\"");
  return poly;
}

std::pair<int, int> parse_mesh_size(const std::string& text) {
  int rows = 0, cols = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &rows, &cols, &tail) != 2 || rows < 2 || cols < 2 ||
      rows > 200 || cols > 200) {
    throw UsageError("--mesh: expected ROWSxCOLS with 2–200 each, got '" + text + "'");
  }
  return {rows, cols};
}

std::string relative_to(const fs::path& target, const fs::path& doc) {
  if (catalog::parse_item_ref(target.string())) return target.string();  // photo:, fabric:
  const fs::path base = fs::absolute(doc).parent_path();
  return fs::relative(fs::absolute(target), base).generic_string();
}

// The document for one region given by options, with the paths as given;
// its scale comes with the photo (apply_scale). Throws UsageError for a bad
// option before any file is read.
MappingDocument document_from_options(const MapOptions& o) {
  MappingDocument doc;
  doc.photo_href = o.photo;
  RegionSpec region;
  region.name = "region";
  region.shape.outline = parse_region(o.region);
  region.feather_px = o.feather;
  if (o.fabric.rfind("color:", 0) == 0) {
    try {
      region.color = parse_color(o.fabric.substr(6));
    } catch (const InputError& e) {
      throw UsageError(std::string("--fabric: ") + e.what());
    }
  } else {
    FabricRef ref;
    ref.id = "fabric";
    if (o.fabric.rfind("procedural:", 0) == 0) {
      ref.procedural = o.fabric.substr(11);
    } else {
      ref.href = o.fabric;
    }
    if (o.fabric_ppcm && !ref.procedural.empty()) {
      throw UsageError(
          "--fabric-ppcm applies to image files; give a procedural fabric's size in "
          "its spec (period=, ppcm=)");
    }
    ref.ppcm = o.fabric_ppcm;
    doc.fabrics.push_back(ref);
    region.fabric_id = ref.id;
  }
  region.placement.rotation_deg = o.rotation;
  try {
    region.shading.mode = parse_shading_mode(o.shading);
  } catch (const InputError& e) {
    throw UsageError(std::string("--shading: ") + e.what());
  }
  region.shading.strength = o.strength;
  region.shading.gloss = o.gloss;
  region.method =
      o.method == "inverse-bilinear" ? WarpMethod::kInverseBilinear : WarpMethod::kTwoPass;
  region.interpolation =
      o.interpolation == "linear" ? Interpolation::kLinear : Interpolation::kMonotoneCubic;
  const auto [rows, cols] = parse_mesh_size(o.mesh);
  // The mesh covers the outline and its feathered edge.
  const cv::Rect2f b = polygon_bounds(region.shape.outline);
  const float grow = 3.0f * o.feather + 1.0f;
  region.source_mesh = make_control_mesh(
      cv::Rect2f(b.x - grow, b.y - grow, b.width + 2 * grow, b.height + 2 * grow), rows, cols);
  region.dest_mesh = region.source_mesh;
  doc.regions.push_back(region);
  return doc;
}

// The region's scale: --px-per-cm; or --px-per-repeat, which makes one repeat
// of the region's fabric span that many photo pixels across; or, with
// neither, as if the photo's height spanned about 2 m.
void apply_scale(const MapOptions& o, int photo_rows, const FabricSet& fabrics,
                 MappingDocument& doc) {
  RegionSpec& region = doc.regions.front();
  region.placement.px_per_cm = o.px_per_cm.value_or(photo_rows / 200.0);
  if (!o.px_per_repeat) return;
  const auto f = fabrics.find(region.fabric_id);
  if (f == fabrics.end()) throw UsageError("--px-per-repeat needs a fabric, not a colour");
  region.placement.px_per_cm = *o.px_per_repeat / f->second.repeat_width_cm();
}

// The document with its file paths relative to where it is saved (catalog
// references and procedural fabrics as they are).
MappingDocument relative_to_saved(MappingDocument doc, const fs::path& saved) {
  doc.photo_href = relative_to(doc.photo_href, saved);
  for (FabricRef& f : doc.fabrics) {
    if (!f.href.empty()) f.href = relative_to(f.href, saved);
  }
  return doc;
}

int run_map(const MapOptions& o) {
  refuse_two_standard_outputs(
      {{"-o", &o.output}, {"--report", &o.report}, {"--save-doc", &o.save_doc}});
  const fs::path output = output_path(o.output);
  try {
    image_format_of(output, o.format);
  } catch (const OutputError&) {
    throw UsageError("-o " + o.output + ": unknown image format '" +
                     (o.format.empty() ? output.extension().string() : o.format) +
                     "' (use png, jpg, tif, bmp or webp; --format names it)");
  }
  const bool from_document = !o.document.empty();
  if (from_document == !o.photo.empty()) {
    throw UsageError(
        "give either a document (toile map DOC.xml) or --photo with --fabric and "
        "--region");
  }
  CatalogRefs refs(o.catalog);
  MappingDocument doc;
  cv::Mat photo;
  FabricSet fabrics;
  std::string doc_name;
  if (from_document) {
    if (!o.region.empty() || !o.fabric.empty()) {
      throw UsageError("--fabric and --region apply only without a document");
    }
    doc_name = o.document;
    const fs::path file = refs.file(o.document, catalog::Kind::kDocument);
    doc = load_mapping_document(file);
    validate_mapping_document(doc, doc_name);
    const fs::path base = file.parent_path();
    const MappingDocument inputs = refs.resolve(doc);
    try {
      photo = load_image(base / inputs.photo_href);
    } catch (const InputError& e) {
      throw InputError(doc_name + ": photo: " + e.what());
    }
    try {
      fabrics = load_fabrics(inputs, base);
    } catch (const InputError& e) {
      throw InputError(doc_name + ": " + e.what());
    }
  } else {
    if (o.fabric.empty() || o.region.empty()) {
      throw UsageError("--photo needs --fabric and --region");
    }
    doc = document_from_options(o);
    photo = load_image(refs.file(o.photo, catalog::Kind::kPhoto));
    doc_name = "command line";
    fabrics = load_fabrics(refs.resolve(doc), {});
    apply_scale(o, photo.rows, fabrics, doc);
    validate_mapping_document(doc, doc_name);
  }

  Mapper mapper(photo);
  MappingStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat result = mapper.render(doc.regions, fabrics, &stats);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  save_image(output, result, 95, o.format);
  if (!o.save_doc.empty()) {
    save_mapping_document(from_document ? doc : relative_to_saved(doc, o.save_doc),
                          output_path(o.save_doc));
  }
  if (!o.report.empty()) {
    const nlohmann::json report = {
        {"width", photo.cols},      {"height", photo.rows},
        {"regions", stats.regions}, {"mapped_pixels", stats.mapped_pixels},
        {"seconds", seconds},       {"output", o.output},
    };
    write_file_atomically(output_path(o.report), report.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

Runner add_map_command(CLI::App& app) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* cmd = app.add_subcommand(
      "map", "Map a fabric onto a photo: render a mapping document, or one region given here");
  cmd->add_option("document", o->document, "Mapping document (XML, or document:NAME) to render");
  cmd->add_option("-o,--output", o->output,
                  "Output image (.png, .jpg, .tif, .bmp, .webp), or - for standard output")
      ->required();
  cmd->add_option("--format", o->format,
                  "Image format of -o when its name has no extension: png (default), jpg, tif, "
                  "bmp, webp")
      ->check(CLI::IsMember({"png", "jpg", "jpeg", "tif", "tiff", "bmp", "webp"}));
  cmd->add_option("--report", o->report,
                  "Write a JSON report (width, height, regions, mapped_pixels, seconds), or - for "
                  "standard output");
  auto* grp = cmd->add_option_group("One region without a document");
  grp->add_option("--photo", o->photo, "Model photo (a file or photo:NAME)");
  grp->add_option("--fabric", o->fabric,
                  "Fabric image file, fabric:NAME from the catalog, procedural:NAME[:key=value,…] "
                  "(plaid, stripes, twill, dots), or color:#rrggbb");
  grp->add_option("--region", o->region, "Region outline in photo pixels: \"x,y x,y x,y …\"");
  grp->add_option("--mesh", o->mesh, "Control mesh ROWSxCOLS over the region's bounds")
      ->capture_default_str();
  grp->add_option("--shading", o->shading, "Shading mode: replace, ratio or luminosity")
      ->capture_default_str();
  grp->add_option("--strength", o->strength, "Shading strength 0–1")
      ->check(finite_range(0.0f, 1.0f))
      ->capture_default_str();
  grp->add_option("--gloss", o->gloss, "Highlight weight 0–1")
      ->check(finite_range(0.0f, 1.0f))
      ->capture_default_str();
  grp->add_option("--feather", o->feather, "Edge feather (pixels)")
      ->check(finite_range(0.0f, 500.0f))
      ->capture_default_str();
  auto* per_cm = grp->add_option("--px-per-cm", o->px_per_cm,
                                 "Photo pixels per cm of fabric (default: photo height / 200)")
                     ->check(kPositiveFinite);
  grp->add_option("--px-per-repeat", o->px_per_repeat,
                  "Photo pixels across one repeat of the fabric (instead of --px-per-cm)")
      ->check(kPositiveFinite)
      ->excludes(per_cm);
  grp->add_option("--fabric-ppcm", o->fabric_ppcm, "Fabric image texels per cm (default 40)")
      ->check(kPositiveFinite);
  grp->add_option("--rotation", o->rotation, "Grain direction, degrees counter-clockwise")
      ->check(finite_range(-3600.0, 3600.0))
      ->capture_default_str();
  grp->add_option("--method", o->method, "Warp: two-pass or inverse-bilinear")
      ->check(CLI::IsMember({"two-pass", "inverse-bilinear"}))
      ->capture_default_str();
  grp->add_option("--interpolation", o->interpolation, "Two-pass curves: linear or monotone-cubic")
      ->check(CLI::IsMember({"linear", "monotone-cubic"}))
      ->capture_default_str();
  grp->add_option("--save-doc", o->save_doc, "Also write the document used");
  add_catalog_option(*cmd, o->catalog);
  return [o] { return run_map(*o); };
}

}  // namespace toile::cli
