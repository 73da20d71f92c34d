#pragma once
// Number checks for the commands' options that CLI11's own let through:
// its ranges pass NaN (every comparison with it is false), and its
// PositiveNumber names DBL_MAX in full when it refuses infinity.

#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace toile::cli {

inline const CLI::Validator kFinite(
    [](std::string& text) {
      const double v = std::strtod(text.c_str(), nullptr);
      return std::isfinite(v) ? std::string() : "must be a finite number, got " + text;
    },
    "FINITE");

inline const CLI::Validator kPositiveFinite(
    [](std::string& text) {
      const double v = std::strtod(text.c_str(), nullptr);
      return std::isfinite(v) && v > 0 ? std::string()
                                       : "must be a positive finite number, got " + text;
    },
    "POSITIVE");

}  // namespace toile::cli
