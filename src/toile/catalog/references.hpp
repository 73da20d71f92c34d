#pragma once
// Catalog references (`photo:NAME`, `fabric:NAME`, `style:NAME`,
// `document:NAME`) resolved to what they name. The command line and the
// studio both resolve through these, so that a reference in a mapping
// document means the same thing wherever the document is opened.

#include <filesystem>
#include <string_view>

#include "toile/catalog/catalog.hpp"
#include "toile/mapping/document.hpp"

namespace toile::catalog {

/// The item that the reference `text` (`KIND:NAME`, see parse_item_ref)
/// names, which must be of `kind`. Throws InputError for a reference to
/// another kind or to a missing item.
Item referenced_item(const Catalog& catalog, std::string_view text, Kind kind);

/// The stored file (an absolute path) of the item referenced_item() finds.
/// Throws InputError as it does, and for an item without a file (a built-in
/// fabric preset).
std::filesystem::path referenced_file(const Catalog& catalog, std::string_view text, Kind kind);

/// A mapping document's fabric as load_fabrics() reads it. For a
/// `fabric:NAME` href: the stored image (an absolute path), with the catalog
/// fabric's scale where `fabric` gives none (the document's own scale wins),
/// or the catalog fabric's procedural spec. Any other fabric as it is.
/// Throws InputError as referenced_item(), for a fabric with neither an
/// image nor a spec (a physical preset), and for a scale given to a
/// procedural fabric (its spec holds its scale).
FabricRef resolve_fabric_ref(const Catalog& catalog, const FabricRef& fabric);

}  // namespace toile::catalog
