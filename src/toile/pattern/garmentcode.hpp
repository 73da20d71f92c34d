#pragma once
// Import of the public GarmentCode sewing-pattern JSON (Korosteleva et al.:
// GarmentCode, and the older garment_pattern_generator files of the same
// authors) into a Garment. What is read and how it maps to the model is
// specified in docs/formats/garmentcode-import.md.

#include <filesystem>
#include <string>
#include <string_view>

#include "toile/pattern/garment.hpp"

namespace toile {

/// Imports one GarmentCode specification as a pattern of one garment. The
/// garment is named `pattern.name` when the file has one, else after `name`'s
/// file stem without "_specification". Each panel becomes a piece: units
/// converted to cm, curved edges flattened at kCurveToleranceCm, the outline
/// made counter-clockwise (a clockwise panel is reversed), each panel edge k
/// a NamedEdge "ek"; each stitch becomes a seam. `name` (usually the file
/// path) starts every message. Throws InputError naming the place by its
/// JSON pointer (`/pattern/panels/front/edges/3`) and what was expected, or
/// the byte offset of a syntax error.
Pattern import_garmentcode(std::string_view text, const std::string& name);

/// Reads and imports a GarmentCode file; throws InputError naming the file.
Pattern load_garmentcode(const std::filesystem::path& path);

/// Whether the text is a JSON object with a `pattern.panels` object, as
/// GarmentCode files are (Toile's own format has none). Never throws.
bool looks_like_garmentcode(std::string_view text);

}  // namespace toile
