#pragma once
// Where the Style and Fabric bars find model photos and fabrics: the catalog
// (src/toile/catalog). The bars see only this interface, so tests and other
// sources of assets can stand in for it.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QImage>
#include <QString>

#include "toile/mapping/document.hpp"

namespace toile::studio {

struct PhotoAsset {
  std::string name;  ///< unique in the library
  std::string href;  ///< what a document records (`photo:NAME`)
  std::filesystem::path file;
  QImage thumbnail;
};

struct FabricAsset {
  std::string name;  ///< unique in the library
  FabricRef ref;     ///< what a document records: `fabric:NAME`
  QImage thumbnail;
};

class AssetLibrary {
 public:
  virtual ~AssetLibrary() = default;
  /// What the library is, for the bars' tool tips ("folder …").
  virtual QString description() const = 0;
  virtual std::vector<PhotoAsset> photos() = 0;
  virtual std::vector<FabricAsset> fabrics() = 0;
  /// Adds a fabric image file (copied into the library) and returns it.
  /// Throws InputError for a file that is not a readable image.
  virtual FabricAsset add_fabric(const std::filesystem::path& image) = 0;
  /// Where the document of a photo lives (it may not exist yet): opening a
  /// photo from the Style bar reopens this document or starts it.
  virtual std::filesystem::path document_for(const PhotoAsset& photo) = 0;
  /// The file a document's photo href names: for a catalog reference
  /// (`photo:NAME`) the stored file; nothing for any other href. Throws
  /// InputError for a reference to a missing item.
  virtual std::optional<std::filesystem::path> resolve_photo(const std::string& href) = 0;
  /// A fabric as load_fabrics() reads it: a `fabric:NAME` href replaced by
  /// the stored file (absolute) or the procedural spec, with the catalog's
  /// scale where `ref` gives none; any other fabric as it is. Throws
  /// InputError as catalog::resolve_fabric_ref(), which the catalog uses.
  virtual FabricRef resolve_fabric(const FabricRef& ref) = 0;
};

/// Largest side of the bars' thumbnails, pixels.
inline constexpr int kThumbnailSide = 160;

/// The catalog in `dir` as the bars' library: its photos, and its fabrics
/// that have an image or a procedural spec (physical presets without one
/// are for draping). The studio keeps one mapping document per photo in
/// `dir/studio/`, named after the photo. On its first use by the studio the
/// catalog gets the built-in sample photo (with its document) and a few
/// procedural colourways. Throws InputError or OutputError as open_catalog.
std::unique_ptr<AssetLibrary> open_catalog_library(const std::filesystem::path& dir);

/// The catalog folder when none is given: $TOILE_STUDIO_LIBRARY, else the
/// catalog's own default (catalog::default_catalog_dir(): $TOILE_CATALOG, …).
std::filesystem::path default_library_dir();

}  // namespace toile::studio
