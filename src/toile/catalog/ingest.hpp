#pragma once
// Reading the files an add brings into the catalog, with the checks a
// user's files need, before anything is stored: images decoded under the
// size caps of image_io.hpp, patterns parsed and measured, documents parsed
// and their catalog references found. Shared by every catalog backend.

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/catalog/catalog.hpp"

namespace toile::catalog {

/// A file read whole, with the extension it is stored under.
struct FileBytes {
  std::string bytes;
  std::string ext;  ///< lower case with the dot; ".jpeg" → ".jpg", ".tif" → ".tiff"
};

/// The lower-case extension a file is stored under, ".jpeg" as ".jpg" and
/// ".tif" as ".tiff".
std::string stored_extension(const std::filesystem::path& path);

/// The extensions of the images toile reads, as stored.
bool is_image_extension(const std::string& ext);

/// Reads an image file and decodes it (8-bit BGR). Throws InputError naming
/// the file for a missing file, an extension that is not an image's, or
/// data that is truncated, oversized or undecodable.
FileBytes read_image_file(const std::filesystem::path& path, cv::Mat& decoded);

/// Reads a pattern file (.cloth, pattern JSON or GarmentCode JSON) and
/// measures its pieces. Throws InputError naming the file.
FileBytes read_style_file(const std::filesystem::path& path, StyleData& style);

/// A document's references to catalog items, by role.
struct DocumentRefs {
  std::string type;  ///< "mapping" or "drape"
  std::vector<std::pair<std::string, ItemRef>> refs;
};

/// Reads a mapping document (.xml, docs/formats/mapping-xml.md) or a drape
/// set-up (.json, docs/formats/catalog.md) and lists the `kind:NAME`
/// references it makes. Throws InputError naming the file.
FileBytes read_document_file(const std::filesystem::path& path, DocumentRefs& refs);

/// A name for an item made from a file name: its stem with every character
/// outside [A-Za-z0-9._-] replaced by '-', and `kind-` before one that is
/// empty or all digits.
std::string name_from_file(const std::filesystem::path& path, Kind kind);

/// Throws InputError unless `name` is a valid item name.
void validate_name(const std::string& name);

/// Tags trimmed, lower-cased, sorted and without repeats; throws InputError
/// for an empty tag or one with a comma or a control character.
std::vector<std::string> normalized_tags(const std::vector<std::string>& tags);

/// Throws InputError (naming `what`) for properties out of range, both a
/// ppcm and a repeat, or scales outside image_io's sensible limits.
void validate_fabric_data(const FabricData& fabric, const std::string& what);

}  // namespace toile::catalog
