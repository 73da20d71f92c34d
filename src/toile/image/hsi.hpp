#pragma once
// The HSI colour model of the paper (docs/paper.md §2.3, Eq. 2–6), with the
// notes' corrections applied and its singularities handled.

namespace toile {

/// An RGB colour with channels in [0, 1] (sRGB-encoded values, as the paper
/// uses them: no linearisation).
struct Rgb {
  float r = 0, g = 0, b = 0;
};

/// Hue in degrees [0, 360), saturation and intensity in [0, 1].
struct Hsi {
  float h = 0, s = 0, i = 0;
};

/// RGB → HSI, Eq. (2). Grey pixels (θ is 0/0) get H = 0; black pixels (S is
/// 0/0) get S = 0; the arccos argument is clamped to [−1, 1].
Hsi rgb_to_hsi(Rgb c);

/// HSI → RGB by sector, Eq. (3)–(6) with the corrections (BR sector subtracts
/// 240°, B = 3I·b). The result may leave the RGB cube (R = I(1 + 2S) at H = 0);
/// it is not clipped here, see clip_to_gamut_keeping_hue().
Rgb hsi_to_rgb(Hsi c);

/// Brings a colour with non-negative channels into [0, 1]³ while keeping its
/// HSI hue and, where possible, its intensity: the colour is moved toward the
/// grey of the same intensity until its largest channel is 1. A colour whose
/// intensity is ≥ 1 becomes white. (Inline: the renderer's inner loop uses it.)
inline Rgb clip_to_gamut_keeping_hue(Rgb c) {
  const float mx = c.r > c.g ? (c.r > c.b ? c.r : c.b) : (c.g > c.b ? c.g : c.b);
  if (mx <= 1.0f) return c;
  const float i = (c.r + c.g + c.b) * (1.0f / 3.0f);
  if (i >= 1.0f) return {1.0f, 1.0f, 1.0f};
  // Moving toward grey (i, i, i) keeps the ratios (R−I):(G−I):(B−I), hence the
  // hue of Eq. (2), and the intensity; only the saturation drops.
  const float t = (1.0f - i) / (mx - i);
  return {i + t * (c.r - i), i + t * (c.g - i), i + t * (c.b - i)};
}

/// HSI intensity I = (R + G + B) / 3 (Eq. 2).
inline float hsi_intensity(Rgb c) {
  return (c.r + c.g + c.b) * (1.0f / 3.0f);
}

/// Rec. 601 luma on the encoded values, the "luminosity" of image editors.
inline float luma(Rgb c) {
  return 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
}

}  // namespace toile
