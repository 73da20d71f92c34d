#include "cli/catalog_refs.hpp"

#include "toile/catalog/references.hpp"

namespace toile::cli {

using catalog::Kind;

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

catalog::Catalog& CatalogRefs::catalog() {
  if (!catalog_) catalog_ = open_cli_catalog(dir_);
  return *catalog_;
}

std::string CatalogRefs::file(const std::string& text, Kind kind) {
  if (!catalog::parse_item_ref(text)) return text;
  return catalog::referenced_file(catalog(), text, kind).string();
}

MappingDocument CatalogRefs::resolve(const MappingDocument& doc) {
  MappingDocument out = doc;
  out.photo_href = file(doc.photo_href, Kind::kPhoto);
  for (FabricRef& f : out.fabrics) {
    if (catalog::parse_item_ref(f.href)) f = catalog::resolve_fabric_ref(catalog(), f);
  }
  return out;
}

FabricProperties CatalogRefs::drape_fabric(const std::string& text) {
  if (!catalog::parse_item_ref(text)) return fabric_preset(text);
  return catalog::referenced_item(catalog(), text, Kind::kFabric).fabric->physics;
}

}  // namespace toile::cli
