#include "cli/catalog_refs.hpp"

#include "toile/error.hpp"

namespace toile::cli {
namespace {

using catalog::Item;
using catalog::Kind;

// The item a reference of `kind` names; nothing when `text` is no reference.
std::optional<Item> referenced(const std::string& text, Kind kind, const std::string& dir) {
  const auto ref = catalog::parse_item_ref(text);
  if (!ref) return std::nullopt;
  if (ref->kind != kind) {
    throw InputError(text + ": names a " + std::string(catalog::to_string(ref->kind)) +
                     ", expected a " + std::string(catalog::to_string(kind)));
  }
  return catalog::resolve_item(*open_cli_catalog(dir), text);
}

}  // namespace

void add_catalog_option(CLI::App& cmd, std::string& dir) {
  cmd.add_option("--catalog", dir,
                 "Catalog folder for photo:, fabric:, style: references (default $TOILE_CATALOG, "
                 "else $XDG_DATA_HOME/toile, else ~/.local/share/toile)");
}

std::unique_ptr<catalog::Catalog> open_cli_catalog(const std::string& dir) {
  return catalog::open_catalog(dir.empty() ? catalog::default_catalog_dir()
                                           : std::filesystem::path(dir));
}

const CLI::Validator& existing_file_or_item_ref() {
  static const CLI::Validator v(
      [](std::string& text) {
        return catalog::parse_item_ref(text) ? std::string() : CLI::ExistingFile(text);
      },
      "FILE or KIND:NAME");
  return v;
}

std::string catalog_file(const std::string& text, Kind kind, const std::string& dir) {
  const std::optional<Item> item = referenced(text, kind, dir);
  if (!item) return text;
  if (!item->file) {
    throw InputError(text + ": has no file (a built-in fabric); give a fabric with an image");
  }
  return open_cli_catalog(dir)->file_path(*item->file).string();
}

MappingDocument resolve_catalog_refs(const MappingDocument& doc, const std::string& dir) {
  MappingDocument out = doc;
  out.photo_href = catalog_file(doc.photo_href, Kind::kPhoto, dir);
  for (FabricRef& f : out.fabrics) {
    const std::string ref = f.href;
    const std::optional<Item> item = referenced(ref, Kind::kFabric, dir);
    if (!item) continue;
    const catalog::FabricData& data = *item->fabric;
    if (!data.procedural.empty()) {
      if (f.ppcm || f.repeat_cm) {
        throw InputError(ref + ": a procedural fabric (" + data.procedural +
                         ") gives its scale in its spec, not by ppcm or repeat-cm");
      }
      f.href.clear();
      f.procedural = data.procedural;
      continue;
    }
    if (!item->file) {
      throw InputError(ref +
                       ": has no image (a physical preset); add one with `toile catalog "
                       "add-fabric FILE --preset " +
                       item->name + "`");
    }
    f.href = open_cli_catalog(dir)->file_path(*item->file).string();
    if (!f.ppcm && !f.repeat_cm) {  // the document's own scale wins
      f.ppcm = data.ppcm;
      if (data.repeat) f.repeat_cm = cv::Point2d(data.repeat->width_cm, data.repeat->height_cm);
    }
  }
  return out;
}

FabricProperties drape_fabric(const std::string& text, const std::string& dir) {
  const std::optional<Item> item = referenced(text, Kind::kFabric, dir);
  return item ? item->fabric->physics : fabric_preset(text);
}

}  // namespace toile::cli
