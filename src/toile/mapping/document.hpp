#pragma once
// The mapping document (docs/paper.md §2: "mesh points and paths are vectors,
// stored as XML, which is also the document format"). Specified in
// docs/formats/mapping-xml.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/image/color.hpp"
#include "toile/image/shading.hpp"
#include "toile/mapping/fabric_placement.hpp"
#include "toile/mapping/region.hpp"
#include "toile/warp/control_mesh.hpp"
#include "toile/warp/curve.hpp"

namespace toile {

inline constexpr int kMappingDocumentVersion = 1;

enum class WarpMethod { kTwoPass, kInverseBilinear };

/// The ranges a document's values must lie in; the reader (with line
/// numbers) and validate_mapping_document() (for documents built in code)
/// check the same ones.
struct Range {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};
namespace limits {
inline constexpr Range kCoordinate{-1e6, 1e6};  ///< outline, hole and mesh points, pixels
inline constexpr Range kMeshSide{2, 1000};      ///< rows, cols
inline constexpr Range kFeather{0, 500};        ///< pixels
inline constexpr Range kPxPerCm{1e-3, 1e5};
inline constexpr Range kRotation{-3600, 3600};  ///< degrees
inline constexpr Range kOffsetCm{-1e6, 1e6};
inline constexpr Range kUnit{0, 1};                   ///< strength, gloss
inline constexpr Range kReferencePercentile{0.5, 1};  ///< a lit level, not a shadow
inline constexpr Range kTexelsPerCm{1e-3, 1e4};       ///< fabric ppcm, also via repeat-cm
}  // namespace limits

std::string_view to_string(WarpMethod method);
std::string_view to_string(Interpolation interpolation);

/// A fabric the document uses: an image file (relative to the document) or a
/// procedural spec, with its physical resolution.
struct FabricRef {
  std::string id;
  std::string href;                      ///< image file; empty for a procedural fabric
  std::string procedural;                ///< spec for make_procedural_fabric(); empty for a file
  std::optional<double> ppcm;            ///< texels per cm (image files only)
  std::optional<cv::Point2d> repeat_cm;  ///< or the repeat's size in cm (image files only)
  friend bool operator==(const FabricRef&, const FabricRef&) = default;
};

struct RegionSpec {
  std::string name;
  RegionShape shape;
  float feather_px = 0.0f;
  std::string fabric_id;           ///< empty when the region has a colour
  std::optional<cv::Vec3b> color;  ///< solid colour (BGR), the paper's Color bar
  FabricPlacement placement;
  ShadingParams shading;
  WarpMethod method = WarpMethod::kTwoPass;
  Interpolation interpolation = Interpolation::kMonotoneCubic;
  ControlMesh source_mesh, dest_mesh;
  friend bool operator==(const RegionSpec&, const RegionSpec&) = default;
};

struct MappingDocument {
  std::string photo_href;  ///< image file, relative to the document
  std::vector<FabricRef> fabrics;
  std::vector<RegionSpec> regions;

  const FabricRef* find_fabric(std::string_view id) const;
  friend bool operator==(const MappingDocument&, const MappingDocument&) = default;
};

/// Parses a document. `name` is used in messages, which give the line and
/// what was expected. Throws InputError.
MappingDocument parse_mapping_document(std::string_view xml, const std::string& name);

/// Reads a document file; throws InputError naming the file and line.
MappingDocument load_mapping_document(const std::filesystem::path& path);

/// The document as XML text; parse_mapping_document() reads it back equal.
std::string mapping_document_to_xml(const MappingDocument& doc);

/// Saves atomically; throws OutputError.
void save_mapping_document(const MappingDocument& doc, const std::filesystem::path& path);

/// Checks everything the reader checks, for documents built in code: every
/// value within its `limits` range, every region's fabric exists (or it has
/// a colour), outlines and holes have ≥ 3 finite points and enclose an area,
/// meshes match in topology and do not fold over (convex cells for the
/// inverse bilinear method). Throws InputError naming the region.
void validate_mapping_document(const MappingDocument& doc, const std::string& name);

}  // namespace toile
