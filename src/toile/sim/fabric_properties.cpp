#include "toile/sim/fabric_properties.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "toile/error.hpp"

namespace toile {

namespace {

// Sources. Stretch, shear and bending of measured fabrics are the lowest-strain
// samples of Wang, O'Brien & Ramamoorthi 2011, "Data-driven elastic models for
// cloth: modeling and measurement" (SIGGRAPH), as ARCSim distributes them
// (materials/*.json: "stretching" rows C11, C12, C22, C33 in N/m; "bending" in
// the units ARCSim reads, taken here as N·m). Wang et al. do not say which of
// C11/C22 is the warp; the stiffer one is taken as the warp (woven fabrics are
// usually stiffer along the warp) — an engineering reading.
// Areal densities are the usual trade ranges for each fabric.
// Damping (1e-4 s) is an engineering choice: on the stiffest stretch modes of a
// 1–2 cm grid (ω ≈ 10⁴ rad/s) it gives a damping ratio of about 0.5, which
// keeps the explicit integrator's stable step at about 60% of its undamped
// limit (explicit_time_step_limit()).
// Friction is an engineering choice of the order reported for textiles against
// skin (0.2–0.6; Derler & Gerhardt 2012, "Tribology of skin", Tribol. Lett. 45).
// Thickness is a typical caliper for each fabric — an engineering choice.
const std::array<FabricProperties, 5> kPresets = {{
    {
        .name = "cotton_shirting",
        .areal_density = 120.0,  // poplin / oxford shirting: 110–130 g/m²
        // Wang et al. 2011 "white dots on black", a light woven of 128 g/m²:
        .stretch_warp = 2027.0,  // C22
        .stretch_weft = 2002.0,  // C11
        .shear = 19.2,           // C33
        .bending = 51.7e-6,      // first bending sample
        .damping = 1e-4,
        .friction = 0.4,
        .thickness = 0.25e-3,
    },
    {
        .name = "denim",
        // 11 oz/yd² × 33.906 (g/m²)/(oz/yd²) = 373 g/m², the nominal weight of
        // the denim measured by Wang et al. (they weighed 324 g/m²).
        .areal_density = 373.0,
        // Wang et al. 2011 "11oz black denim":
        .stretch_warp = 1014.0,  // C22
        .stretch_weft = 205.0,   // C11
        .shear = 53.4,           // C33
        .bending = 64.2e-6,      // first bending sample
        .damping = 1e-4,
        .friction = 0.5,
        .thickness = 0.7e-3,
    },
    {
        .name = "silk_charmeuse",
        // 19 momme × 4.34 (g/m²)/momme = 82 g/m².
        .areal_density = 82.0,
        // Wang et al. measured no silk. Engineering choice: a quarter of the
        // light woven's stretch, a quarter of its shear and a tenth of its
        // bending, because charmeuse is a fine satin that drapes and shears
        // far more easily than shirting.
        .stretch_warp = 500.0,
        .stretch_weft = 500.0,
        .shear = 5.0,
        .bending = 5e-6,
        .damping = 1e-4,
        .friction = 0.25,  // smoother than cotton: engineering choice
        .thickness = 0.15e-3,
    },
    {
        .name = "jersey_knit",
        .areal_density = 165.0,  // single cotton jersey: 150–180 g/m²
        // Wang et al. 2011 "gray interlock", the cotton knit of a T-shirt:
        .stretch_warp = 34.5,  // C22
        .stretch_weft = 16.6,  // C11
        .shear = 36.9,         // C33
        .bending = 23.2e-6,    // first bending sample
        .damping = 1e-4,
        .friction = 0.4,
        .thickness = 0.6e-3,
    },
    {
        .name = "wool_suiting",
        .areal_density = 265.0,  // worsted suiting: 250–280 g/m²
        // Wang et al. measured no suiting. Engineering choice: between the two
        // measured wovens above, nearer the light one in stretch (a fine
        // worsted) and above both in bending (suiting is crisp).
        .stretch_warp = 1500.0,
        .stretch_weft = 1300.0,
        .shear = 30.0,
        .bending = 80e-6,
        .damping = 1e-4,
        .friction = 0.45,
        .thickness = 0.45e-3,
    },
}};

bool positive(double x) {
  return std::isfinite(x) && x > 0.0;
}
bool non_negative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

std::span<const FabricProperties> fabric_presets() {
  return kPresets;
}

const FabricProperties& fabric_preset(std::string_view name) {
  std::string names;
  for (const FabricProperties& preset : kPresets) {
    if (preset.name == name) return preset;
    names += (names.empty() ? "" : ", ") + preset.name;
  }
  throw InputError("unknown fabric preset '" + std::string(name) + "'; the presets are " + names);
}

void validate_fabric(const FabricProperties& f) {
  const auto require = [&](bool ok, const char* what) {
    if (!ok) throw InputError("fabric '" + f.name + "': " + what);
  };
  require(positive(f.areal_density), "areal density must be positive (g/m²)");
  require(positive(f.stretch_warp) && positive(f.stretch_weft),
          "stretch stiffness must be positive (N/m)");
  require(positive(f.shear), "shear stiffness must be positive (N/m)");
  require(non_negative(f.bending), "bending rigidity must be ≥ 0 (N·m)");
  require(non_negative(f.damping), "damping must be ≥ 0 (s)");
  require(non_negative(f.friction), "friction must be ≥ 0");
  require(positive(f.thickness), "thickness must be positive (m)");
}

FabricsByPiece::FabricsByPiece(const FabricProperties& fabric) : by_piece_{fabric} {}

FabricsByPiece::FabricsByPiece(std::vector<FabricProperties> by_piece)
    : by_piece_(std::move(by_piece)) {
  if (by_piece_.empty()) throw InputError("a fabric per piece needs at least one fabric");
}

const FabricProperties& FabricsByPiece::of_piece(int piece) const {
  if (by_piece_.size() == 1) return by_piece_.front();
  if (piece < 0 || piece >= static_cast<int>(by_piece_.size())) {
    throw InputError("no fabric for piece " + std::to_string(piece) + " (fabrics for " +
                     std::to_string(by_piece_.size()) + " pieces)");
  }
  return by_piece_[static_cast<std::size_t>(piece)];
}

double FabricsByPiece::thickest() const {
  double thickness = 0.0;
  for (const FabricProperties& f : by_piece_) thickness = std::max(thickness, f.thickness);
  return thickness;
}

void FabricsByPiece::validate(int piece_count) const {
  for (const FabricProperties& f : by_piece_) validate_fabric(f);
  if (by_piece_.size() > 1 && piece_count > static_cast<int>(by_piece_.size())) {
    throw InputError("the cloth has " + std::to_string(piece_count) + " pieces but fabrics for " +
                     std::to_string(by_piece_.size()));
  }
}

}  // namespace toile
