#pragma once
// Where the Style and Fabric bars find model photos and fabrics. The bars see
// only this interface; the folder library below is what the studio uses
// until the catalog (src/toile/catalog) is available to it.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <QImage>
#include <QString>

#include "toile/mapping/document.hpp"

namespace toile::studio {

struct PhotoAsset {
  std::string name;  ///< unique in the library
  std::filesystem::path file;
  QImage thumbnail;
};

struct FabricAsset {
  std::string name;  ///< unique in the library
  FabricRef ref;     ///< what a document records: an absolute href or a procedural spec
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
};

/// Largest side of the bars' thumbnails, pixels.
inline constexpr int kThumbnailSide = 160;

/// A library in a folder: `photos/`, `fabrics/` (image files) and
/// `documents/` (one mapping document per photo, named after it), plus the
/// built-in procedural fabrics. A new library gets the built-in sample photo
/// and its document. Throws OutputError when the folder cannot be written.
std::unique_ptr<AssetLibrary> open_folder_library(const std::filesystem::path& dir);

/// The library folder when none is given: $TOILE_STUDIO_LIBRARY, else
/// the studio's data folder (QStandardPaths::AppDataLocation) / "library".
std::filesystem::path default_library_dir();

/// A thumbnail of a fabric: a few repeats tiled, `side` pixels square.
QImage fabric_thumbnail(const FabricImage& fabric, int side);

}  // namespace toile::studio
