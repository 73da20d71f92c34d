#pragma once
// The edits the studio makes to a mapping document, as free functions over
// plain values (no Qt), so that each can be tested on its own and every undo
// command is a before/after pair of documents.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "toile/mapping/document.hpp"

namespace toile::studio {

/// Default control mesh of a new region, rows × cols.
inline constexpr int kDefaultMeshRows = 5, kDefaultMeshCols = 5;

/// The source mesh a region gets: a regular rows × cols grid over the
/// outline's bounds grown by its feathered edge (three radii and a pixel, as
/// `toile map --region` does), so that the mesh covers every pixel the mask does.
ControlMesh mesh_over_region(const RegionShape& shape, float feather_px, int rows, int cols);

/// A new region on a photo of `photo_size`: the outline, an undeformed
/// default mesh over it, a fabric scale that makes the photo's height about
/// 2 m (the CLI's default), ratio shading with a little gloss, 0.8 px feather.
/// It shows `fabric_id` or, when that is empty, `color`.
RegionSpec make_region(const Polygon& outline, const std::string& name, cv::Size photo_size,
                       const std::string& fabric_id, cv::Vec3b color);

/// A name "region N" not used by any region of `doc`.
std::string unused_region_name(const MappingDocument& doc);

/// The id of a fabric of `doc` equal to `ref` but for its id; otherwise `ref`
/// is added under an id made from `ref.id` (with -2, -3… when taken) and
/// that id is returned.
std::string add_fabric(MappingDocument& doc, FabricRef ref);

/// Sets a region's outline; an undeformed mesh (destination equal to the
/// source) is regenerated to cover the new outline, a deformed one is kept
/// as the designer bent it.
void set_outline(RegionSpec& region, const Polygon& outline);

/// Regenerates a region's mesh with `rows` × `cols` points, undeformed.
void regenerate_mesh(RegionSpec& region, int rows, int cols);

/// The hrefs of `doc` (photo and fabric files), relative to `from_dir` (or
/// absolute), rewritten relative to `to_dir`; an empty `to_dir` makes them
/// absolute. Procedural fabrics are left alone.
void rebase_hrefs(MappingDocument& doc, const std::filesystem::path& from_dir,
                  const std::filesystem::path& to_dir);

/// The topmost region (the last in paint order) whose outline contains `p`,
/// or -1.
int region_at(const MappingDocument& doc, cv::Point2f p);

}  // namespace toile::studio
