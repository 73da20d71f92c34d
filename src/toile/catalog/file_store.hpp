#pragma once
// The catalog's content-addressed file store, beside its database (any
// backend's): `files/ab/<sha256>.<ext>` for the items' files and
// `thumbnails/ab/<key>.jpg` for their thumbnails, where `ab` is the first two
// digits of the name. A file is written once, atomically (temporary file,
// fsync, rename), so equal bytes are stored once and a killed writer leaves
// either no file or the whole file, plus at most a temporary file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/catalog/catalog.hpp"

namespace toile::catalog {

/// The name of a photo's or fabric's thumbnail: its file's hash, or for a
/// procedural fabric the hash of its spec; empty for other items.
std::string thumbnail_key(const Item& item);
/// The thumbnail name of a procedural fabric of that spec.
std::string procedural_thumbnail_key(std::string_view spec);

class FileStore {
 public:
  explicit FileStore(std::filesystem::path root);

  std::filesystem::path path(const StoredFile& file) const;
  std::filesystem::path thumbnail_path(std::string_view key) const;

  /// How `bytes` are stored: named by their hash, under the lower-case
  /// extension `ext` (with its dot).
  static StoredFile describe(std::string_view bytes, const std::string& ext);
  /// Writes the file unless it is already there. Throws OutputError.
  void ensure(const StoredFile& file, std::string_view bytes) const;
  bool has(const StoredFile& file) const;
  /// Removes a file and its thumbnail; a missing one is not an error.
  void remove(const StoredFile& file) const;

  /// Writes a thumbnail of `bgr` (at most kThumbnailSide a side, JPEG).
  void write_thumbnail(const cv::Mat& bgr, std::string_view key) const;

  /// Everything in the store, for check().
  struct Listing {
    std::vector<std::filesystem::path> files, temp_files, thumbnails;
  };
  Listing scan() const;
  /// The hash a store file or thumbnail is named by (its stem).
  static std::string key_of(const std::filesystem::path& path);

 private:
  std::filesystem::path root_;
};

}  // namespace toile::catalog
