#include "cli/catalog_refs.hpp"

#include "toile/catalog/references.hpp"

namespace toile::cli {
namespace {

using catalog::Item;
using catalog::Kind;

// The item a reference of `kind` names; nothing when `text` is no reference
// (the catalog is opened only for a reference).
std::optional<Item> referenced(const std::string& text, Kind kind, const std::string& dir) {
  if (!catalog::parse_item_ref(text)) return std::nullopt;
  return catalog::referenced_item(*open_cli_catalog(dir), text, kind);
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
  if (!catalog::parse_item_ref(text)) return text;
  return catalog::referenced_file(*open_cli_catalog(dir), text, kind).string();
}

MappingDocument resolve_catalog_refs(const MappingDocument& doc, const std::string& dir) {
  MappingDocument out = doc;
  out.photo_href = catalog_file(doc.photo_href, Kind::kPhoto, dir);
  for (FabricRef& f : out.fabrics) {
    if (catalog::parse_item_ref(f.href)) f = catalog::resolve_fabric_ref(*open_cli_catalog(dir), f);
  }
  return out;
}

FabricProperties drape_fabric(const std::string& text, const std::string& dir) {
  const std::optional<Item> item = referenced(text, Kind::kFabric, dir);
  return item ? item->fabric->physics : fabric_preset(text);
}

}  // namespace toile::cli
