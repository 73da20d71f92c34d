#pragma once
// Toile's own pattern file: garments with their pieces, named edges, seams
// and constraint points, everything the model of garment.hpp holds, as JSON.
// Specified in docs/formats/pattern-json.md.

#include <filesystem>
#include <string>
#include <string_view>

#include "toile/pattern/garment.hpp"

namespace toile {

/// The newest version this Toile reads and writes; a pattern without
/// version 2's keys (sizes, notches and the other marks) is written as 1.
inline constexpr int kPatternJsonVersion = 2;

/// Parses a pattern file's text. `name` (usually the file path) starts every
/// message. Throws InputError naming the place by its JSON pointer
/// (`/garments/0/pieces/2/outline`) and what was expected there, or the byte
/// offset of a syntax error. Each garment is then checked with
/// validate_garment(), except that seam lengths are not compared: a pattern
/// may gather one side of a seam onto a shorter one (GarmentCode does).
Pattern parse_pattern_json(std::string_view text, const std::string& name);

/// Reads a pattern file; throws InputError naming the file.
Pattern load_pattern_json(const std::filesystem::path& path);

/// The pattern as JSON text; parse_pattern_json() reads it back equal, every
/// double bit for bit. Throws OutputError for what JSON cannot hold (a
/// non-finite number, a name that is not valid UTF-8).
std::string pattern_to_json(const Pattern& pattern);

/// Saves atomically; throws OutputError.
void save_pattern_json(const Pattern& pattern, const std::filesystem::path& path);

}  // namespace toile
