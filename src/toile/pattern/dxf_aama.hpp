#pragma once
// DXF-AAMA (AAMA-292) and DXF-ASTM (ASTM D6673) pattern files, the garment
// CAD systems' exchange format: one style per file, a block per piece and
// size, layers by meaning (1 boundary, 2 turn points, 4 notches, 6 mirror
// line, 7 grain line, 8 internal lines, 13 drill holes, 14 sew line, 80–83
// typed notches). Specified in docs/formats/dxf-aama.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// A DXF-AAMA/ASTM file as read: its style in every size it holds.
struct DxfPattern {
  std::string style;        ///< "Style Name", else the file's stem
  std::string sample_size;  ///< "Sample Size"; empty when not given
  /// One garment per size, in the order the file first gives each; each
  /// garment's `size` names it. No seams: the file has none.
  std::vector<Garment> sizes;
  std::string units;         ///< the unit the coordinates were read in: "mm", "cm" or "in"
  std::string units_stated;  ///< "METRIC", "ENGLISH", "$INSUNITS 4", …; empty when none
  std::string encoding;      ///< how its text was decoded (DxfDocument::encoding)
  /// What was guessed or left out (a unit that did not fit the pieces'
  /// sizes, a sew line that does not close, …), for the user.
  std::vector<std::string> notes;
};

/// Reads a DXF-AAMA or DXF-ASTM file. Each block with a layer-1 boundary is a
/// piece: the boundary chained from its segments (closed within 0.5 mm);
/// its sew line, where layer 14 gives a closed one, is the outline and the
/// boundary the cut line; a half piece with a mirror line is unfolded;
/// turn points become the ends of the piece's edges (named e1, e2, … from
/// the first turn point along the outline). Coordinates are taken in the
/// unit the file states (METRIC: mm, ENGLISH: inches, $INSUNITS) unless the
/// pieces' sizes say otherwise (a largest piece outside 10 cm – 2.5 m in it
/// but inside in mm, cm or inches: that one, with a note). Throws
/// InputError naming `name` and the entity's line for malformed content, a
/// block without a boundary, a boundary that does not close, or a file with
/// no piece blocks.
DxfPattern parse_dxf_aama(std::string_view bytes, const std::string& name);
DxfPattern load_dxf_aama(const std::filesystem::path& path);

/// Garments (the sizes of one style: one name, distinct sizes) as a
/// DXF-AAMA file (R12 ASCII, METRIC, mm) that parse_dxf_aama() reads back
/// with the same pieces: outlines, cut lines, edge ends as turn points,
/// notches, grain, internal lines, drill holes, names, sizes, quantities and
/// materials. What DXF-AAMA cannot hold (seams, edge names, placement,
/// constraint points, fabric) is listed in `dropped`, when given. Throws
/// OutputError for garments that are not sizes of one style.
std::string dxf_aama_text(const std::vector<Garment>& sizes,
                          std::vector<std::string>* dropped = nullptr);
void save_dxf_aama(const std::vector<Garment>& sizes, const std::filesystem::path& path,
                   std::vector<std::string>* dropped = nullptr);

}  // namespace toile
