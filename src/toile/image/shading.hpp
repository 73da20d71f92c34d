#pragma once
// The photo's shading (illumination) per region, docs/paper.md §2.3: what the
// photo's intensity contributes to each mapped pixel. The renderer combines
// it with a prepared fabric texel (c, A) as
//
//     out = c · ((1 − strength) · A + K · beta) + gloss · highlight
//
// where (c, A) and K come from the fabric (see prepare_fabric_texture) and
// beta, highlight come from the photo (compute_shading). Every mode is of
// this form, so a fabric swap never recomputes the photo's side.

#include <string>
#include <string_view>

#include <opencv2/core.hpp>

namespace toile {

enum class ShadingMode {
  /// The paper: the fabric keeps its hue and saturation and takes the photo's
  /// HSI intensity I. c = rgb / I_fabric, A = I_fabric, beta = strength · I_photo.
  kReplace,
  /// Fabric colour × I_photo / I_ref, I_ref a high percentile of I in the
  /// region: keeps the fabric's own lightness pattern. c = rgb, A = 1,
  /// beta = strength · I_photo / I_ref.
  kRatio,
  /// The fabric's luma set to the photo's luma scaled so that the region's
  /// reference level shows the fabric's mean luma (an image editor's
  /// "luminosity" blend). c = rgb / Y_fabric, A = Y_fabric, K = mean Y_fabric,
  /// beta = strength · Y_photo / Y_ref.
  kLuminosity,
};

std::string_view to_string(ShadingMode mode);
/// Parses "replace", "ratio" or "luminosity"; throws InputError otherwise.
ShadingMode parse_shading_mode(std::string_view text);

struct ShadingParams {
  ShadingMode mode = ShadingMode::kRatio;
  float strength = 1.0f;              ///< 0 = the flat fabric, 1 = full photo shading
  float gloss = 0.0f;                 ///< 0–1, weight of the highlight term
  float reference_percentile = 0.9f;  ///< I_ref (Y_ref) as this quantile of the region
  friend bool operator==(const ShadingParams&, const ShadingParams&) = default;
};

/// Per-pixel photo terms over a region's rectangle (CV_32FC1 each).
struct ShadingField {
  cv::Mat beta;                  ///< see the modes above
  cv::Mat highlight;             ///< max(0, I − local diffuse level), 0–1
  float reference_level = 1.0f;  ///< I_ref or Y_ref actually used
};

/// Computes the shading of `photo_roi` (8-bit BGR) inside `mask` (CV_8UC1 of
/// the same size, > 0 inside the region). The diffuse level for the highlight
/// is a mask-normalised box blur of I whose radius grows with the region.
ShadingField compute_shading(const cv::Mat& photo_roi, const cv::Mat& mask,
                             const ShadingParams& params);

}  // namespace toile
