#pragma once
// Moving items in and out of a catalog as plain files: export writes an
// item's file and its metadata (NAME.catalog.json, item_to_json); import
// adds a folder of images as photos or fabrics, reading the metadata that
// an export wrote beside them. Works on any backend.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "toile/catalog/catalog.hpp"

namespace toile::catalog {

/// Writes `item`'s file as DIR/NAME.EXT (when it has one) and DIR/NAME.catalog.json,
/// creating DIR; returns the files written. Throws OutputError.
std::vector<std::filesystem::path> export_item(const Catalog& catalog, const Item& item,
                                               const std::filesystem::path& dir);

struct ImportReport {
  std::vector<AddResult> added;     ///< in file-name order; `added` false for duplicates
  std::vector<std::string> errors;  ///< one message per file that was refused
};

/// Adds every image in DIR (not its subfolders) as a `kind` (photo or
/// fabric; without one, the kind its NAME.catalog.json records, else
/// fabric). A bad image is reported in `errors` and the others still added.
/// Throws InputError when DIR is not a folder or `kind` is not photo/fabric.
ImportReport import_folder(Catalog& catalog, const std::filesystem::path& dir,
                           std::optional<Kind> kind);

}  // namespace toile::catalog
