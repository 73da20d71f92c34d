#pragma once
// The 2.5D mapping pipeline (docs/paper.md §2.5): for each region, warp the
// fabric through the region's mesh, apply the photo's shading, and composite
// into the region. What does not depend on the fabric is cached per region, so
// swapping a fabric, a colour, the placement or the gloss costs one pass.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/mapping/document.hpp"
#include "toile/mapping/fabric.hpp"
#include "toile/mapping/region_render.hpp"

namespace toile {

using FabricSet = std::map<std::string, FabricImage, std::less<>>;

/// Loads every fabric of `doc`: image files relative to `base_dir`, or
/// procedural specs; ppcm / repeat-cm set the resolution (default: 40
/// texels per cm for files, the generator's own for procedural fabrics).
/// Throws InputError naming the fabric and file.
FabricSet load_fabrics(const MappingDocument& doc, const std::filesystem::path& base_dir);

struct MappingStats {
  std::size_t regions = 0;        ///< regions rendered
  std::size_t mapped_pixels = 0;  ///< pixels written (alpha > 0)
  std::size_t cache_hits = 0;     ///< regions whose cache was reused
};

class Mapper {
 public:
  /// `photo` is 8-bit BGR; the Mapper keeps a reference-counted copy header.
  explicit Mapper(cv::Mat photo);

  const cv::Mat& photo() const { return photo_; }

  /// Renders `regions` over the photo in order, each with its fabric from
  /// `fabrics` (by id) or its colour. Regions must be valid
  /// (validate_mapping_document). Pixels outside every region are the
  /// photo's, bit for bit.
  cv::Mat render(const std::vector<RegionSpec>& regions, const FabricSet& fabrics,
                 MappingStats* stats = nullptr);

  /// The cache for a region, rebuilt only when its shape, mesh, method or
  /// shading (other than gloss) changed since the last call.
  const RegionCache& region_cache(std::size_t index, const RegionSpec& region,
                                  bool* reused = nullptr);

  /// The texture of a fabric prepared for a shading mode, kept while the
  /// fabric image (its serial) and its resolution are the same.
  const FabricTexture& texture(const std::string& key, const FabricImage& fabric, ShadingMode mode);

 private:
  struct CachedRegion {
    bool built = false;
    RegionSpec geometry;  // the fields the cache depends on
    RegionCache cache;
  };
  struct CachedTexture {
    std::uint64_t serial;  // of the FabricImage it was made from
    cv::Point2d texels_per_cm;
    FabricTexture texture;
  };
  cv::Mat photo_;
  std::vector<CachedRegion> regions_;
  std::map<std::pair<std::string, ShadingMode>, CachedTexture> textures_;
};

/// The fields of a region the cache depends on (fabric, colour, placement
/// and gloss cleared), for comparing two specs.
RegionSpec cache_geometry(const RegionSpec& region);

/// Builds a region's cache from scratch.
RegionCache build_region(const cv::Mat& photo, const RegionSpec& region);

}  // namespace toile
