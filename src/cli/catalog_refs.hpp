#pragma once
// Catalog references in place of files on the command line: `photo:NAME`,
// `fabric:NAME`, `style:NAME`, `document:NAME` (toile map, toile drape).
// The catalog is opened only when a reference is used, and then once.

#include <memory>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>

#include "toile/catalog/catalog.hpp"
#include "toile/mapping/document.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile::cli {

/// Adds `--catalog DIR` (the catalog that references name; default
/// $TOILE_CATALOG, else $XDG_DATA_HOME/toile, else ~/.local/share/toile).
void add_catalog_option(CLI::App& cmd, std::string& dir);

/// The catalog in `dir`, or the default one when `dir` is empty.
std::unique_ptr<catalog::Catalog> open_cli_catalog(const std::string& dir);

/// CLI11's ExistingFile, letting catalog references through.
const CLI::Validator& existing_file_or_item_ref();

/// Resolves the catalog references of one command against one catalog,
/// opened at the first reference and kept for the rest of the command (never
/// for a command that has none).
class CatalogRefs {
 public:
  /// `dir`: the --catalog folder, empty for the default one.
  explicit CatalogRefs(std::string dir) : dir_(std::move(dir)) {}

  /// `text` itself, or for a reference to an item of `kind` its stored
  /// file. Throws InputError for a missing item, another kind, or an item
  /// without a file.
  std::string file(const std::string& text, catalog::Kind kind);

  /// The document with its catalog references (photo, fabrics) replaced by
  /// what they name: stored files (absolute paths), procedural specs, and
  /// the catalog fabric's scale where the document gives none.
  MappingDocument resolve(const MappingDocument& doc);

  /// A fabric preset, or for `fabric:NAME` the catalog fabric's physical
  /// properties.
  FabricProperties drape_fabric(const std::string& text);

 private:
  catalog::Catalog& catalog();

  std::string dir_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

}  // namespace toile::cli
