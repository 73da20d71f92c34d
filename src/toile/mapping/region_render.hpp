#pragma once
// The cached half of the mapping: everything about a region that does not
// depend on the fabric (which pixels, how much of each, the source-plane point
// each shows, the photo's shading there), packed so that applying a fabric or
// colour is one streaming pass over the region's pixels.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/image/shading.hpp"
#include "toile/mapping/fabric.hpp"
#include "toile/mapping/fabric_placement.hpp"
#include "toile/warp/sampling_map.hpp"

namespace toile {

/// One mapped pixel: 16 bytes.
struct CachedPixel {
  float u, v;               ///< source-plane point, relative to the fabric origin (pixels)
  float beta;               ///< photo shading term (shading.hpp)
  std::uint16_t highlight;  ///< highlight term × 65535
  std::uint8_t alpha;       ///< region mask × mesh coverage, 0–255
  std::int8_t lod;          ///< 16 · log2 of the map's footprint (source px per pixel)
};
static_assert(sizeof(CachedPixel) == 16);

struct RegionCache {
  /// A horizontal run of mapped pixels: photo row y, columns [x0, x1), whose
  /// pixels start at pixels[first].
  struct Run {
    int y, x0, x1;
    std::uint32_t first;
  };
  std::vector<Run> runs;
  std::vector<CachedPixel> pixels;
  cv::Size image_size;        ///< the photo the runs belong to
  cv::Point2d fabric_origin;  ///< source-plane point where the fabric starts
  float strength = 1.0f;      ///< shading strength the beta terms were made with
};

/// Packs a region's mask (CV_8UC1 over map.roi), sampling map and shading
/// into a cache. Pixels with zero mask or zero coverage are left out.
RegionCache build_region_cache(const cv::Mat& mask, const SamplingMap& map,
                               const ShadingField& shading, float strength,
                               cv::Point2d fabric_origin, cv::Size image_size);

/// Maps `fabric` into the cached region of `image` (8-bit BGR, the photo or
/// the result of earlier regions) with trilinear (mip-mapped) filtering,
/// blending by alpha: out = image + α(mapped −
/// image). Pixels outside the region are not touched. `gloss` weights the
/// highlight term.
void render_region(const RegionCache& cache, const FabricTexture& fabric,
                   const FabricPlacement& placement, float gloss, cv::Mat& image);

/// Whether render_region() uses its AVX2 path (eight pixels at a time) on
/// this CPU; set_vector_renderer_enabled(false) forces the one-pixel path,
/// for tests that compare the two and for benchmarks.
bool use_vector_renderer();
void set_vector_renderer_enabled(bool enabled);

}  // namespace toile
