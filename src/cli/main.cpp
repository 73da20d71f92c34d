// `toile`: Toile's command line for batch work.

#include <cstdio>
#include <exception>
#include <map>
#include <new>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "toile/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Toile: virtual garment sampling (2.5D fabric mapping, 3D draping)", "toile"};
  app.set_version_flag("--version", "toile 0.1.0");
  app.require_subcommand(1);
  std::map<CLI::App*, toile::cli::Runner> runners;
  auto add = [&](toile::cli::Runner (*make)(CLI::App&)) {
    toile::cli::Runner run = make(app);
    runners.emplace(app.get_subcommands({}).back(), std::move(run));
  };
  add(toile::cli::add_map_command);
  add(toile::cli::add_demo_command);
  add(toile::cli::add_pattern_command);
  add(toile::cli::add_drape_command);
  add(toile::cli::add_catalog_command);

  try {
    toile::cli::refuse_empty_arguments(std::vector<std::string>(argv + 1, argv + argc));
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "toile: %s\n", e.what());
    return toile::cli::kExitUsage;
  } catch (const toile::cli::UsageError& e) {
    std::fprintf(stderr, "toile: %s\n", e.what());
    return toile::cli::kExitUsage;
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const toile::cli::UsageError& e) {
    std::fprintf(stderr, "toile: %s\n", e.what());
    return toile::cli::kExitUsage;
  } catch (const toile::InputError& e) {
    std::fprintf(stderr, "toile: %s\n", e.what());
    return toile::cli::kExitBadInput;
  } catch (const toile::OutputError& e) {
    std::fprintf(stderr, "toile: %s\n", e.what());
    return toile::cli::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "toile: out of memory\n");
    return toile::cli::kExitBadInput;
  } catch (const std::exception& e) {
    // A failure the checks above did not foresee: still one line, never an abort.
    std::fprintf(stderr, "toile: internal error: %s\n", e.what());
    return toile::cli::kExitBadInput;
  }
  return toile::cli::kExitUsage;
}
