#pragma once
// The `toile` command's subcommands. Each registers its options on the
// application and returns the function that runs it; the function returns
// the process exit code (0 success, 1 bad input files) and may throw
// toile::InputError / toile::OutputError, which main() reports.

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "toile/drape/drape.hpp"
#include "toile/mesh/mesh_io.hpp"

namespace toile::cli {

/// Thrown for a bad command-line value that CLI11 cannot check by itself;
/// main() reports it with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Runner = std::function<int()>;

/// The exit codes of every command (docs/cli.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;  ///< bad input, or an output that cannot be written
inline constexpr int kExitUsage = 2;
inline constexpr int kExitQualityFailed = 3;  ///< the result failed its quality checks

/// Throws UsageError for an empty argument: none of the commands takes
/// one, and CLI11 2.3 loops forever on two empty arguments before a short
/// option cluster (`toile map "" "" -mesh`; found by fuzzing). main() and
/// the fuzz target check before parsing.
void refuse_empty_arguments(const std::vector<std::string>& args);

/// The path to write an output named on the command line: "-" is the
/// process's standard output (file_io.hpp's kStandardOutputPath).
std::filesystem::path output_path(const std::string& arg);

/// An output option and the value given for it, for
/// refuse_two_standard_outputs.
struct NamedOutput {
  std::string_view option;
  const std::string* value;
};

/// Throws UsageError when more than one output is "-" (they would be mixed
/// on standard output); returns whether one is, so that the command sends
/// its messages to stderr.
bool refuse_two_standard_outputs(std::initializer_list<NamedOutput> outputs);

/// Throws UsageError for a folder option given as "-".
void refuse_standard_output_folder(std::string_view option, const std::string& value);

/// Throws UsageError when a file output's name ends in another extension
/// than `extension` (any case; "-", "" and a name without one pass, as
/// /dev/null or a FIFO): a glTF written as drape.png would open in nothing.
/// `writes` says what the option writes.
void refuse_other_extension(std::string_view option, const std::string& value,
                            std::string_view extension, std::string_view writes);

Runner add_map_command(CLI::App& app);
Runner add_demo_command(CLI::App& app);
Runner add_pattern_command(CLI::App& app);
Runner add_drape_command(CLI::App& app);
Runner add_catalog_command(CLI::App& app);

/// The built-in garment `toile drape` drapes without --pattern.
inline constexpr std::string_view kDefaultDrapeGarment = "sleeveless_dress";

/// What `toile drape` does; `toile demo` runs one too.
struct DrapeJob {
  std::string body, avatar, landmarks;  ///< no body file: the avatar (default size)
  ImportOptions import_options;
  Facing facing = Facing::kAuto;
  std::string pattern, garment, fabric;  ///< no pattern: the built-in sample `garment`
  std::string size;                      ///< the size of a graded pattern (empty: its sample size)
  /// FILE[:GARMENT][@FABRIC], inner first: the layered form (no --pattern).
  std::vector<std::string> layers;
  /// PIECE=FABRIC (LAYER.PIECE=FABRIC with layers): a piece's own fabric.
  std::vector<std::string> piece_fabrics;
  std::string catalog;  ///< for style:/fabric: references; empty: the default catalog
  double grid_cm = 2.0;
  PlacementMode placement = PlacementMode::kPattern;
  Integrator integrator = Integrator::kXpbd;
  /// mm the cloth keeps from itself; 0: no self-collision.
  double self_collision_mm = 1e3 * DrapeSettings().solver.self_collision_thickness;
  bool no_octree = false;
  DrapeStage stop_after = DrapeStage::kDraped;
  std::string glb = "drape.glb", obj, renders, fit_map, report;  ///< empty: not written
  int render_size = 1024;
  bool quiet = false;
};

/// Runs a drape job; returns 0, or kExitQualityFailed when the drape's
/// verdict is failed or, stopped after sewing, its seams did not close (the
/// outputs are still written).
int run_drape(const DrapeJob& job);

}  // namespace toile::cli
