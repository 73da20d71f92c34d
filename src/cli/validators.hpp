#pragma once
// Number checks for the commands' options that CLI11's own let through:
// its ranges pass NaN (every comparison with it is false), and its
// PositiveNumber names DBL_MAX in full when it refuses infinity.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace toile::cli {

/// A number from `low` to `high`: one message for NaN, infinity and out of
/// range alike.
inline CLI::Validator finite_range(double low, double high) {
  const auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  const std::string range = number(low) + " to " + number(high);
  return CLI::Validator(
      [low, high, range](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return std::isfinite(v) && v >= low && v <= high && end != text.c_str()
                   ? std::string()
                   : "must be a number from " + range + ", got " + text;
      },
      "NUMBER in [" + range + "]");
}

inline const CLI::Validator kPositiveFinite(
    [](std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      return std::isfinite(v) && v > 0 && end != text.c_str()
                 ? std::string()
                 : "must be a positive finite number, got " + text;
    },
    "POSITIVE");

}  // namespace toile::cli
