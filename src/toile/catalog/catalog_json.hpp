#pragma once
// Items as JSON: the `--json` output of `toile catalog` and the metadata
// files that export writes and import reads (docs/formats/catalog.md).

#include <string>

#include <nlohmann/json.hpp>

#include "toile/catalog/catalog.hpp"

namespace toile::catalog {

/// Every field of the item; `file` is null for items without a file.
nlohmann::json item_to_json(const Item& item);

/// The add options and fabric data that an item's JSON (item_to_json)
/// records: name, title, tags and, for a fabric, its "fabric" object. Throws
/// InputError naming `where` for a field of the wrong type.
struct ItemMetadata {
  std::optional<Kind> kind;
  AddOptions options;
  FabricData fabric;
};
ItemMetadata metadata_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace toile::catalog
