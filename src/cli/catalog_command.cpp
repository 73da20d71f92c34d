// `toile catalog`: the catalog of model photos, fabrics, styles and
// documents (docs/formats/catalog.md). Aligned text for people, --json for
// scripts.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/catalog_refs.hpp"
#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "toile/catalog/catalog_json.hpp"
#include "toile/catalog/transfer.hpp"
#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile::cli {
namespace {

using catalog::Item;
using catalog::Kind;

struct CatalogOptions {
  std::string dir;
  bool json = false;
  // add-*
  std::string file, name, title;
  std::vector<std::string> tags;
  // add-fabric
  std::string repeat_cm, preset, composition;
  std::optional<double> ppcm;
  double grain_deg = 0.0;
  // list, search, import
  std::string kind, tag;
  std::vector<std::string> words;
  // show, remove, export, import
  std::string item, folder;
  bool repair = false;
};

void print_json(const nlohmann::json& j) {
  std::printf("%s\n", j.dump(2).c_str());
}

std::string label(const Item& item) {
  return std::string(catalog::to_string(item.kind)) + " '" + item.name + "' (#" +
         std::to_string(item.id) + ")";
}

// An item's JSON with the paths of this catalog's files.
nlohmann::json item_json(const catalog::Catalog& cat, const Item& item) {
  nlohmann::json j = catalog::item_to_json(item);
  j["path"] = item.file ? nlohmann::json(cat.file_path(*item.file).string()) : nlohmann::json();
  return j;
}

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

// Columns padded to their widest cell (by bytes; titles in other scripts
// may then sit a little off).
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()));
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    std::printf("%s\n", line.c_str());
  }
}

std::string size_text(const Item& item) {
  if (item.width > 0) return std::to_string(item.width) + "x" + std::to_string(item.height);
  if (item.fabric && !item.fabric->procedural.empty()) return "procedural";
  return "-";
}

int print_items(const catalog::Catalog& cat, const std::vector<Item>& items, bool json) {
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Item& item : items) out.push_back(item_json(cat, item));
    print_json(out);
    return 0;
  }
  std::vector<std::vector<std::string>> rows = {{"ID", "KIND", "NAME", "SIZE", "TITLE", "TAGS"}};
  for (const Item& item : items) {
    rows.push_back({std::to_string(item.id), std::string(catalog::to_string(item.kind)), item.name,
                    size_text(item), item.title, join(item.tags, ",")});
  }
  print_table(rows);
  return 0;
}

int print_added(const catalog::Catalog& cat, const catalog::AddResult& r, bool json) {
  if (json) {
    print_json({{"added", r.added}, {"item", item_json(cat, r.item)}});
  } else {
    std::printf("%s %s\n", r.added ? "added" : "already in the catalog:", label(r.item).c_str());
  }
  return 0;
}

catalog::AddOptions add_options(const CatalogOptions& o) {
  catalog::AddOptions a;
  a.name = o.name;
  a.title = o.title;
  a.tags = o.tags;
  return a;
}

catalog::FabricData fabric_data(const CatalogOptions& o, const catalog::Catalog& cat) {
  catalog::FabricData f;
  f.ppcm = o.ppcm;
  f.grain_deg = o.grain_deg;
  f.composition = o.composition;
  if (!o.repeat_cm.empty()) {
    double w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(o.repeat_cm.c_str(), "%lf,%lf%c", &w, &h, &tail) != 2 || !(w > 0) || !(h > 0) ||
        w > 1e5 || h > 1e5) {
      throw UsageError("--repeat-cm: expected W,H in cm (positive), got '" + o.repeat_cm + "'");
    }
    f.repeat = catalog::RepeatSize{w, h};
  }
  if (!o.preset.empty()) {
    // A catalog fabric's properties (the built-in presets are seeded there),
    // else a built-in preset that was removed from the catalog.
    const auto from_catalog = cat.find(Kind::kFabric, o.preset);
    f.physics = from_catalog ? from_catalog->fabric->physics : fabric_preset(o.preset);
    if (f.composition.empty() && from_catalog) f.composition = from_catalog->fabric->composition;
  }
  return f;
}

std::optional<Kind> kind_option(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    return catalog::parse_kind(text);
  } catch (const InputError& e) {
    throw UsageError(std::string("--kind: ") + e.what());
  }
}

int show(const catalog::Catalog& cat, const Item& item, bool json) {
  const fs::path thumbnail = cat.thumbnail(item);
  if (json) {
    nlohmann::json j = item_json(cat, item);
    j["thumbnail"] = thumbnail.empty() ? nlohmann::json() : nlohmann::json(thumbnail.string());
    print_json(j);
    return 0;
  }
  std::vector<std::vector<std::string>> rows = {
      {"id", std::to_string(item.id)},
      {"kind", std::string(catalog::to_string(item.kind))},
      {"name", item.name},
      {"title", item.title},
      {"tags", join(item.tags, ", ")},
      {"source", item.source},
      {"added", item.created},
  };
  if (item.file) {
    rows.push_back({"file", cat.file_path(*item.file).string()});
    rows.push_back({"bytes", std::to_string(item.file->bytes)});
  }
  if (item.width > 0) rows.push_back({"size", size_text(item) + " px"});
  if (!thumbnail.empty()) rows.push_back({"thumbnail", thumbnail.string()});
  if (item.fabric) {
    const catalog::FabricData& f = *item.fabric;
    const FabricProperties& p = f.physics;
    const auto num = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", v);
      return std::string(buf);
    };
    if (!f.procedural.empty()) rows.push_back({"procedural", f.procedural});
    if (f.ppcm) rows.push_back({"ppcm", num(*f.ppcm)});
    if (f.repeat) {
      rows.push_back(
          {"repeat", num(f.repeat->width_cm) + " x " + num(f.repeat->height_cm) + " cm"});
    }
    rows.push_back({"grain", num(f.grain_deg) + " deg"});
    rows.push_back({"composition", f.composition});
    rows.push_back({"density", num(p.areal_density) + " g/m2"});
    rows.push_back(
        {"stretch", num(p.stretch_warp) + " (warp) " + num(p.stretch_weft) + " (weft) N/m"});
    rows.push_back({"shear", num(p.shear) + " N/m"});
    rows.push_back({"bending", num(p.bending) + " N m"});
    rows.push_back({"damping", num(p.damping) + " s"});
    rows.push_back({"friction", num(p.friction)});
    rows.push_back({"thickness", num(p.thickness * 1e3) + " mm"});
  }
  if (item.style) {
    rows.push_back({"format", item.style->format});
    for (const catalog::StylePiece& p : item.style->pieces) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%.1f x %.1f cm, %.0f cm2", p.width_cm, p.height_cm,
                    p.area_cm2);
      rows.push_back({"piece", p.garment + "/" + p.piece + ": " + buf});
    }
  }
  if (item.document) {
    rows.push_back({"document", item.document->type});
    for (const catalog::DocumentInput& in : item.document->inputs) {
      rows.push_back(
          {"uses", in.role + " " + in.item.name + " (#" + std::to_string(in.item.id) + ")"});
    }
  }
  for (const catalog::ItemHandle& h : item.used_by) {
    rows.push_back({"used by", h.name + " (#" + std::to_string(h.id) + ")"});
  }
  print_table(rows);
  return 0;
}

nlohmann::json paths_json(const std::vector<fs::path>& paths) {
  nlohmann::json j = nlohmann::json::array();
  for (const fs::path& p : paths) j.push_back(p.string());
  return j;
}

int check(catalog::Catalog& cat, bool repair, bool json) {
  const catalog::CheckReport r = cat.check(repair);
  if (json) {
    print_json({{"clean", r.clean()},
                {"repaired", r.repaired},
                {"database_errors", r.database_errors},
                {"search_index_stale", r.search_index_stale},
                {"missing_files", r.missing_files},
                {"orphan_files", paths_json(r.orphan_files)},
                {"temp_files", paths_json(r.temp_files)},
                {"orphan_thumbnails", paths_json(r.orphan_thumbnails)},
                {"missing_thumbnails", r.missing_thumbnails}});
    return r.clean() ? 0 : 1;
  }
  const char* fixed = r.repaired ? " (removed)" : "";
  for (const std::string& e : r.database_errors) std::printf("database: %s\n", e.c_str());
  for (const std::string& m : r.missing_files) std::printf("missing file: %s\n", m.c_str());
  if (r.search_index_stale) {
    std::printf("search index out of date%s\n", r.repaired ? " (rebuilt)" : "");
  }
  for (const fs::path& p : r.orphan_files) std::printf("orphan file%s: %s\n", fixed, p.c_str());
  for (const fs::path& p : r.temp_files) std::printf("temporary file%s: %s\n", fixed, p.c_str());
  for (const fs::path& p : r.orphan_thumbnails) {
    std::printf("orphan thumbnail%s: %s\n", fixed, p.c_str());
  }
  if (!r.missing_thumbnails.empty()) {
    std::printf("%zu thumbnails %s\n", r.missing_thumbnails.size(),
                r.repaired ? "made" : "to make (made on demand, or by --repair)");
  }
  const bool orphans = !r.orphan_files.empty() || !r.temp_files.empty() ||
                       !r.orphan_thumbnails.empty() || r.search_index_stale;
  if (r.clean()) {
    std::printf("catalog %s: ok\n", cat.dir().c_str());
  } else {
    std::printf("catalog %s: %s\n", cat.dir().c_str(),
                orphans && !r.repaired ? "problems found; run toile catalog check --repair"
                                       : "problems that --repair cannot fix");
  }
  return r.clean() ? 0 : 1;
}

int import(catalog::Catalog& cat, const CatalogOptions& o) {
  const catalog::ImportReport r = catalog::import_folder(cat, o.folder, kind_option(o.kind));
  if (o.json) {
    nlohmann::json added = nlohmann::json::array();
    for (const catalog::AddResult& a : r.added) {
      added.push_back({{"added", a.added}, {"item", item_json(cat, a.item)}});
    }
    print_json({{"added", added}, {"errors", r.errors}});
  } else {
    for (const catalog::AddResult& a : r.added) print_added(cat, a, false);
  }
  for (const std::string& e : r.errors) std::fprintf(stderr, "toile: %s\n", e.c_str());
  return r.errors.empty() ? 0 : 1;
}

int run(const CatalogOptions& o, const std::string& sub) {
  const auto cat = open_cli_catalog(o.dir);
  if (sub == "add-photo") return print_added(*cat, cat->add_photo(o.file, add_options(o)), o.json);
  if (sub == "add-fabric") {
    return print_added(*cat, cat->add_fabric(o.file, add_options(o), fabric_data(o, *cat)), o.json);
  }
  if (sub == "add-style") return print_added(*cat, cat->add_style(o.file, add_options(o)), o.json);
  if (sub == "add-document") {
    return print_added(*cat, cat->add_document(o.file, add_options(o)), o.json);
  }
  if (sub == "list") return print_items(*cat, cat->list({kind_option(o.kind), o.tag}), o.json);
  if (sub == "search") {
    return print_items(*cat, cat->search(join(o.words, " "), kind_option(o.kind)), o.json);
  }
  if (sub == "show") return show(*cat, catalog::resolve_item(*cat, o.item), o.json);
  if (sub == "remove") {
    const Item item = catalog::resolve_item(*cat, o.item);
    cat->remove(item.id);
    if (o.json) {
      print_json({{"removed", item_json(*cat, item)}});
    } else {
      std::printf("removed %s\n", label(item).c_str());
    }
    return 0;
  }
  if (sub == "export") {
    const auto written = catalog::export_item(*cat, catalog::resolve_item(*cat, o.item), o.folder);
    if (o.json) {
      print_json({{"files", paths_json(written)}});
    } else {
      for (const fs::path& p : written) std::printf("wrote %s\n", p.c_str());
    }
    return 0;
  }
  if (sub == "import") return import(*cat, o);
  return check(*cat, o.repair, o.json);
}

void add_item_options(CLI::App* cmd, CatalogOptions& o) {
  cmd->add_option("--name", o.name, "Name to refer to it by (default: from the file name)");
  cmd->add_option("--title", o.title, "Title (default: the file name)");
  cmd->add_option("--tag", o.tags, "Tag (repeat for more)")
      ->allow_extra_args(false);  // one word each, so that a file after it stays the file
}

}  // namespace

Runner add_catalog_command(CLI::App& app) {
  auto o = std::make_shared<CatalogOptions>();
  CLI::App* cmd =
      app.add_subcommand("catalog", "The catalog of model photos, fabrics, styles and documents");
  cmd->require_subcommand(1);
  cmd->add_option("--catalog", o->dir,
                  "Catalog folder (default $TOILE_CATALOG, else $XDG_DATA_HOME/toile, else "
                  "~/.local/share/toile)");
  cmd->add_flag("--json", o->json, "Output JSON for scripts");
  const auto sub = [&](const char* name, const char* help) {
    CLI::App* s = cmd->add_subcommand(name, help);
    s->fallthrough();  // --catalog and --json after the subcommand too
    return s;
  };

  CLI::App* photo = sub("add-photo", "Add a model photo");
  photo->add_option("file", o->file, "Image file")->required();
  add_item_options(photo, *o);

  CLI::App* fabric = sub("add-fabric", "Add a fabric image (a swatch or one repeat)");
  fabric->add_option("file", o->file, "Image file")->required();
  add_item_options(fabric, *o);
  auto* repeat = fabric->add_option("--repeat-cm", o->repeat_cm, "The image's size in cm: W,H");
  fabric->add_option("--ppcm", o->ppcm, "The image's pixels per cm")
      ->check(kPositiveFinite)
      ->excludes(repeat);
  fabric->add_option("--preset", o->preset,
                     "Physical properties of this fabric (cotton_shirting by default; any "
                     "catalog fabric)");
  fabric->add_option("--composition", o->composition, "Fibre content, e.g. \"100% linen\"");
  fabric
      ->add_option("--grain", o->grain_deg,
                   "Warp direction in the image, degrees counter-clockwise from up")
      ->check(CLI::Range(-360.0, 360.0));

  CLI::App* style = sub("add-style", "Add a pattern file (.cloth, pattern JSON, GarmentCode)");
  style->add_option("file", o->file, "Pattern file")->required();
  add_item_options(style, *o);

  CLI::App* document =
      sub("add-document", "Add a mapping document (.xml) or a drape set-up (.json)");
  document->add_option("file", o->file, "Document file")->required();
  add_item_options(document, *o);

  CLI::App* list = sub("list", "List items");
  list->add_option("--kind", o->kind, "photo, fabric, style or document");
  list->add_option("--tag", o->tag, "Only items with this tag");

  CLI::App* search = sub("search", "Full-text search of names, titles, tags and compositions");
  search->add_option("text", o->words, "Words (each as a prefix; all must match)")->required();
  search->add_option("--kind", o->kind, "photo, fabric, style or document");

  CLI::App* show = sub("show", "Show an item");
  show->add_option("item", o->item, "ID, KIND:NAME or NAME")->required();

  CLI::App* remove = sub("remove", "Remove an item (and its file when nothing else uses it)");
  remove->add_option("item", o->item, "ID, KIND:NAME or NAME")->required();

  CLI::App* exp = sub("export", "Write an item's file and metadata (NAME.catalog.json) to DIR");
  exp->add_option("item", o->item, "ID, KIND:NAME or NAME")->required();
  exp->add_option("dir", o->folder, "Folder")->required();

  CLI::App* imp = sub("import", "Add a folder of images as fabrics (or photos)");
  imp->add_option("dir", o->folder, "Folder")->required()->check(CLI::ExistingDirectory);
  imp->add_option("--kind", o->kind,
                  "photo or fabric (default: what NAME.catalog.json says, else fabric)");

  CLI::App* chk = sub("check", "Check the database and the file store");
  chk->add_flag("--repair", o->repair,
                "Remove orphan and temporary files, rebuild the search index, make thumbnails");

  return [o, cmd] {
    for (CLI::App* s : cmd->get_subcommands()) {
      if (s->parsed()) return run(*o, s->get_name());
    }
    return 2;
  };
}

}  // namespace toile::cli
