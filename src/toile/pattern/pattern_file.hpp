#pragma once
// Any pattern file Toile reads, by its extension and content: the paper's
// .cloth (docs/formats/cloth.md), Toile's pattern JSON
// (docs/formats/pattern-json.md) or a GarmentCode specification
// (docs/formats/garmentcode-import.md).

#include <filesystem>
#include <optional>

#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/garment.hpp"

namespace toile {

struct PatternFile {
  Pattern pattern;                 ///< the garments, with outlines
  std::optional<ClothFile> cloth;  ///< the file as read, when it is a .cloth file (its own grid)
};

/// Reads a .cloth or .json pattern file; a .json file's content tells Toile's
/// pattern JSON from GarmentCode's. Every garment's structure is checked
/// (validate_garment); seam spans may differ in length (gathers), which
/// check_seam() reports. Throws InputError naming the file for an unknown
/// extension or bad content.
PatternFile load_pattern_file(const std::filesystem::path& path);

}  // namespace toile
