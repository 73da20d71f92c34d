#pragma once
// Any pattern file Toile reads, by its extension and content: the paper's
// .cloth (docs/formats/cloth.md), Toile's pattern JSON
// (docs/formats/pattern-json.md), a GarmentCode specification
// (docs/formats/garmentcode-import.md) or a DXF-AAMA/ASTM file
// (docs/formats/dxf-aama.md).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/garment.hpp"

namespace toile {

struct PatternFile {
  Pattern pattern;                 ///< the garments, with outlines
  std::optional<ClothFile> cloth;  ///< the file as read, when it is a .cloth file (its own grid)
  /// Every size the file's garments come in (a graded DXF: many garments
  /// of one name, a size each), in the file's order; empty when unsized.
  std::vector<std::string> sizes;
  std::string sample_size;  ///< the size the file names as its sample; may be empty
  /// What the reader guessed or left out (a DXF's units, …), for the user.
  std::vector<std::string> notes;

  /// Keeps only the garments of one size; empty: the sample size, else the
  /// first. Nothing changes for an unsized file and an empty `size`. Throws
  /// InputError naming `file` and the sizes it has for a size it lacks.
  void keep_size(const std::string& size, const std::string& file);
};

/// Reads a .cloth, .json or .dxf pattern file, every garment in every size;
/// a .json file's content tells Toile's pattern JSON from GarmentCode's.
/// Every garment's structure is checked (validate_garment); seam spans may
/// differ in length (gathers), which check_seam() reports. Throws
/// InputError naming the file for an unknown extension or bad content.
PatternFile load_pattern_file(const std::filesystem::path& path);

}  // namespace toile
