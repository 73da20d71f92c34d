#pragma once
// A fabric per piece (issue 7, "fabric preset per piece"), GUI-free: which
// preset each piece of a garment wears, the swatch the 3D view textures a
// piece with, the garment's mesh split by piece so each piece wears its
// own, the fabrics the simulation drapes the pieces in, and the studio's side file
// that keeps the choice beside a pattern file (docs/formats/studio-piece-fabrics.md),
// as neither .cloth nor the pattern JSON has a fabric per piece.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "toile/pattern/garment.hpp"
#include "toile/render/scene_renderer.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace toile::studio {

/// A fabric image the garment wears (from a mapping document's region, or
/// a preset's swatch), and the real size of the image (cm) so it repeats at
/// its true scale.
struct GarmentTexture {
  cv::Mat bgr;
  double width_cm = 0.0, height_cm = 0.0;
};

/// Fabric images by piece name.
using PieceTextures = std::map<std::string, GarmentTexture>;
/// Fabric presets (fabric_presets()) by piece name; a piece not named wears
/// the garment's fabric.
using PieceFabrics = std::map<std::string, std::string>;

/// The swatch of a preset: a small woven repeat in the preset's colour
/// (denim an indigo twill, silk a champagne satin, …), 2 × 2 cm. InputError
/// for a name that is not a preset.
GarmentTexture preset_swatch(const std::string& preset);

/// The fabric a piece wears: its own, else `garment_fabric`.
std::string fabric_of(const PieceFabrics& fabrics, const std::string& piece,
                      const std::string& garment_fabric);

/// The physics of the pieces of `garment` that wear their own fabric, by
/// piece name (DrapeSettings::piece_fabrics); a name that is no piece of the
/// garment is left out. InputError for a fabric that is not a preset.
std::map<std::string, FabricProperties> piece_physics(const Garment& garment,
                                                      const PieceFabrics& fabrics);

/// Splits a mesh by piece: `piece_of_vertex` gives each vertex's piece
/// (0 .. pieces−1); a triangle goes to the largest piece index among its
/// corners (a particle welded at a seam keeps the lower piece's index, so
/// the other corners tell). One mesh per piece (empty where a piece has no
/// triangle), each with its vertices, normals, colours and uvs (when the
/// whole has them) and the whole's material; `uv_of_vertex` (may be empty)
/// are kept per vertex alongside in `uvs_out` for texturing.
std::vector<render::SceneMesh> split_by_piece(const render::SceneMesh& whole,
                                              const std::vector<int>& piece_of_vertex, int pieces,
                                              const std::vector<Eigen::Vector2d>& uv_of_vertex,
                                              std::vector<std::vector<Eigen::Vector2d>>* uvs_out);

/// Textures `mesh` with `texture`, its uvs metres of fabric (`uvs_m`, one
/// per vertex): the texture repeats at its real size.
void apply_texture(render::SceneMesh& mesh, const GarmentTexture& texture,
                   const std::vector<Eigen::Vector2d>& uvs_m);

/// The side file of a pattern file: PATTERN + ".fabrics.json".
std::filesystem::path piece_fabrics_file(const std::filesystem::path& pattern_file);
/// Writes the side file (atomically); OutputError naming it on failure.
void save_piece_fabrics(const std::filesystem::path& file, const PieceFabrics& fabrics);
/// Reads it; InputError naming the file and what is wrong (not JSON, not
/// this format, a fabric that is not a preset).
PieceFabrics load_piece_fabrics(const std::filesystem::path& file);

}  // namespace toile::studio
