#pragma once
// The project's own sample garments, drafted from body measurements: a
// two-piece straight skirt, an A-line skirt, a T-shirt (front, back, two
// sleeves) and a sleeveless dress, with seams, constraint points and
// arrangement. data/garments/ holds them as files (`toile pattern samples`).

#include <string>
#include <vector>

#include "toile/pattern/garment.hpp"

namespace toile {

/// The measurements a draft uses (cm). The defaults are EN 13402-3 size 38
/// for women (bust 88, waist 72, hip 96; Table 1 of the standard's size
/// designation: 88/72/96 is "38" in the EU convention), with a height of
/// 168 cm, near the adult female mean of European anthropometric surveys.
struct Measurements {
  double height = 168;
  double bust = 88;
  double waist = 72;
  double hip = 96;
  double waist_to_hip = 20;    ///< vertical
  double waist_to_knee = 58;   ///< vertical
  double shoulder_width = 38;  ///< across the back, shoulder point to shoulder point
  double shoulder_slope = 3;   ///< drop from the shoulder at the neck to the shoulder point
  double neck = 35;            ///< neck circumference
  double armhole_depth = 20;   ///< shoulder to underarm, vertical
  double waist_length = 40;    ///< shoulder (at the neck) to waist, vertical
  double upper_arm = 28;       ///< circumference
};

/// The names of the samples, for help texts and tests.
std::vector<std::string> sample_garment_names();

/// Drafts a sample by name ("straight_skirt", "aline_skirt", "tshirt",
/// "sleeveless_dress"); throws InputError for an unknown name.
Garment make_sample_garment(const std::string& name, const Measurements& m = {});

}  // namespace toile
