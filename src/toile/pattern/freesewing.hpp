#pragma once
// Import of FreeSewing patterns (freesewing.org, the MIT-licensed
// made-to-measure designs): a part's geometry from the pattern's parts file
// (`DESIGN_MODEL_parts.json`: each part's seam and seam-allowance paths in
// mm) and its marks from the SVG beside it (notches, grain and cut-on-fold
// lines, cut counts). Specified in docs/formats/freesewing-import.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// Imports a FreeSewing parts file, with its SVG (`svg_text`, may be empty:
/// no marks). Each part becomes a piece on its sew line (the `seam` path;
/// `sa` its cut line), in cm with y up, counter-clockwise; a part cut on
/// the fold is unfolded; a part cut twice becomes a right and a left piece
/// (the left mirrored). `notes` gets what the file says that Toile does not
/// use (the measurements it was drafted for). Throws InputError naming `name`
/// and the JSON pointer or SVG element for bad content.
Pattern import_freesewing(std::string_view parts_json, std::string_view svg_text,
                          const std::string& name, std::vector<std::string>* notes = nullptr);

/// Reads a parts file and the SVG beside it (the same name without
/// `_parts.json`, if there is one); or an SVG and its parts file.
Pattern load_freesewing(const std::filesystem::path& path, std::vector<std::string>* notes);

/// Whether the text is a FreeSewing parts file (an object with `design` and
/// `parts`). Never throws.
bool looks_like_freesewing(std::string_view text);

}  // namespace toile
