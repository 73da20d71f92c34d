#pragma once
// The .cloth file of the paper's Table 1 (docs/paper.md §3.2): garments made of
// pieces given as grid spans with corrections, and sewing records between
// grid points of two pieces; optional sections carry what Table 1 cannot
// (grid spacing, garment names, fabric, constraint points, arrangement).
// Specified in docs/formats/cloth.md.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "toile/pattern/discretize.hpp"
#include "toile/pattern/garment.hpp"

namespace toile {

inline constexpr int kClothFormatVersion = 1;

struct ClothSpan {
  int y = 0, x1 = 0, x2 = 0;  ///< grid row y, columns x1…x2 inclusive
  friend bool operator==(const ClothSpan&, const ClothSpan&) = default;
};
struct ClothCorrection {
  int y = 0, x = 0;
  double dx = 0, dy = 0, dz = 0;  ///< cm
  friend bool operator==(const ClothCorrection&, const ClothCorrection&) = default;
};
struct ClothPiece {
  std::string name;
  int width = 0, height = 0;  ///< grid cells
  std::vector<ClothSpan> spans;
  std::vector<ClothCorrection> corrections;
  friend bool operator==(const ClothPiece&, const ClothPiece&) = default;
};
struct ClothPoint {
  int y = 0, x = 0;
  friend bool operator==(const ClothPoint&, const ClothPoint&) = default;
};
struct ClothSewing {
  std::string first, second;  ///< piece names
  std::vector<std::pair<ClothPoint, ClothPoint>> pairs;
  friend bool operator==(const ClothSewing&, const ClothSewing&) = default;
};
struct ClothConstraint {
  std::string piece;
  ClothPoint point;
  std::string landmark;
  friend bool operator==(const ClothConstraint&, const ClothConstraint&) = default;
};
struct ClothArrangement {
  std::string piece;
  Arrangement arrangement;
  friend bool operator==(const ClothArrangement&, const ClothArrangement&) = default;
};
struct ClothGarment {
  std::string name;  ///< optional section
  std::vector<ClothPiece> pieces;
  std::vector<ClothSewing> sewings;
  std::string fabric;  ///< optional section
  std::vector<ClothConstraint> constraints;
  std::vector<ClothArrangement> arrangements;
  friend bool operator==(const ClothGarment&, const ClothGarment&) = default;
};
struct ClothFile {
  int workspace_width = 0, workspace_height = 0;  ///< grid cells
  double grid_cm = 1.0;                           ///< optional section; Table 1 files: 1 cm
  std::vector<ClothGarment> garments;
  friend bool operator==(const ClothFile&, const ClothFile&) = default;
};

/// Parses .cloth text; `name` is used in messages ("name:LINE: expected …").
/// Throws InputError.
ClothFile parse_cloth(std::string_view text, const std::string& name);
ClothFile load_cloth(const std::filesystem::path& path);
/// The file as text; parse_cloth() reads it back equal, and writing that
/// again gives the same text.
std::string cloth_to_text(const ClothFile& file);
void save_cloth(const ClothFile& file, const std::filesystem::path& path);

/// The grid nodes of a .cloth piece (spans, moved by its corrections).
GridNodes cloth_piece_nodes(const ClothPiece& piece, double grid_cm);

/// A garment discretised at `grid_cm` into .cloth form: each piece's nodes
/// as spans (its grid shifted so that indices start at 0) and corrections,
/// each seam as a sewing record of paired boundary particles, constraint
/// points at their nearest particle, arrangements kept. Throws InputError
/// naming the seam for a garment with a dart (dart_of), which .cloth
/// cannot hold.
ClothGarment garment_to_cloth(const Garment& garment, double grid_cm);

/// A .cloth garment as a pattern model: each piece's outline is its mesh's
/// boundary loop, each sewing record becomes a seam between the spans its
/// pairs cover (with its direction), constraint points at their nodes.
Garment cloth_to_garment(const ClothGarment& garment, double grid_cm);

}  // namespace toile
