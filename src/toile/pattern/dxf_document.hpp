#pragma once
// A DXF file's ASCII group codes as blocks of entities (the subset pattern
// files use: HEADER variables, BLOCKS and ENTITIES; other sections are
// skipped), with every string decoded to UTF-8. Specified in
// docs/formats/dxf-aama.md.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toile {

/// One group: its code and value, and the file line of its code.
struct DxfGroup {
  int code = 0;
  std::string value;  ///< trimmed, UTF-8
  int line = 0;
};

/// A group's value as a number. Throws InputError naming `file`, the line
/// and `entity` (its type) when it is not a finite number.
double dxf_number(const DxfGroup& group, const std::string& file, const std::string& entity);

struct DxfEntity {
  std::string type;  ///< "LINE", "POLYLINE", "TEXT", …
  std::string layer;
  int line = 0;                     ///< file line of its "0" group
  std::vector<DxfGroup> groups;     ///< its own groups, after the "0"
  std::vector<DxfEntity> vertices;  ///< a POLYLINE's VERTEX entities
  /// The value of the first group with this code, if any.
  const DxfGroup* find(int code) const;
  /// The first group with this code as a number; nothing when absent. Throws
  /// InputError naming the file's line when it is not a finite number.
  std::optional<double> number(int code, const std::string& file) const;
};

struct DxfBlock {
  std::string name;
  int line = 0;
  std::vector<DxfEntity> entities;
};

struct DxfDocument {
  std::map<std::string, DxfGroup> header;  ///< "$ACADVER" → its first value group
  std::vector<DxfBlock> blocks;
  std::vector<DxfEntity> entities;  ///< the ENTITIES section (model space)
  std::string encoding;             ///< how its strings were decoded: "UTF-8", "GBK", "CP1252", …
};

/// The most entities and vertices a file may hold (a pattern file has some
/// thousands; 10 million is refused as not a pattern).
inline constexpr std::size_t kMaxDxfEntities = 10'000'000;

/// Parses an ASCII DXF. Strings are taken as UTF-8 when the whole file is
/// valid UTF-8, else in the code page $DWGCODEPAGE names, else as GBK when
/// every string decodes as GBK, else as CP1252. Throws InputError naming
/// `name` and the line for a binary DXF, a code that is not a number, a
/// value missing at the end, a section, block or polyline left open, or too
/// many entities.
DxfDocument parse_dxf(std::string_view bytes, const std::string& name);

}  // namespace toile
