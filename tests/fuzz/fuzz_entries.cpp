#include "fuzz_entries.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/dxf_aama.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/pattern_json.hpp"

namespace toile::fuzz {
namespace {

std::string_view text(Bytes data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// Runs a reader; a refusal of bad input is its job (its message is
// returned), anything else escapes.
template <class Reader>
std::string refusing_bad_input(Reader&& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

std::string mapping_xml(Bytes data) {
  return refusing_bad_input([&] {
    const MappingDocument doc = parse_mapping_document(text(data), "fuzz.xml");
    validate_mapping_document(doc, "fuzz.xml");
  });
}

std::string cloth(Bytes data) {
  return refusing_bad_input([&] {
    const ClothFile file = parse_cloth(text(data), "fuzz.cloth");
    // What a drape does with it next: the garments, checked.
    for (const ClothGarment& g : file.garments) {
      validate_garment(cloth_to_garment(g, file.grid_cm), 2 * file.grid_cm);
    }
  });
}

std::string pattern_json(Bytes data) {
  return refusing_bad_input([&] { (void)parse_pattern_json(text(data), "fuzz.json"); });
}

std::string garmentcode(Bytes data) {
  return refusing_bad_input([&] { (void)import_garmentcode(text(data), "fuzz.json"); });
}

std::string dxf(Bytes data) {
  return refusing_bad_input([&] {
    const DxfPattern p = parse_dxf_aama(text(data), "fuzz.dxf");
    // What `pattern convert` does next: every size written back out.
    try {
      (void)dxf_aama_text(p.sizes);
    } catch (const OutputError&) {
      // Sizes the writer refuses (two blocks of one size and name): said, not a bug.
    }
  });
}

std::string mesh(Bytes data) {
  // Assimp reads files: the bytes go to one in memory-backed /dev/shm when
  // there is one, named .obj, or .glb when they start like glTF binary.
  const bool glb = data.size() >= 4 && text(data).substr(0, 4) == "glTF";
  const std::filesystem::path dir =
      std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  const std::filesystem::path file =
      dir / ("toile-fuzz-" + std::to_string(getpid()) + (glb ? ".glb" : ".obj"));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data.data()),
              static_cast<std::streamsize>(data.size()));
  }
  std::string refusal = refusing_bad_input([&] { (void)import_mesh(file); });
  std::error_code ec;
  std::filesystem::remove(file, ec);
  // The message names the temporary file; say "fuzz.obj" as the others do.
  if (const auto at = refusal.find(file.string()); at != std::string::npos) {
    refusal.replace(at, file.string().size(), glb ? "fuzz.glb" : "fuzz.obj");
  }
  return refusal;
}

std::string image(Bytes data) {
  (void)sniff_image_size(data);
  return refusing_bad_input([&] { (void)decode_image(data, "fuzz.png"); });
}

std::string cli_args(Bytes data) {
  // argv: NUL-separated words; the first picks the command.
  std::vector<std::string> words(1);
  for (const std::uint8_t c : data) {
    if (c == 0) {
      words.emplace_back();
    } else {
      words.back().push_back(static_cast<char>(c));
    }
  }
  CLI::App app{"toile", "toile"};
  app.require_subcommand(1);
  // The runners own the options the parse writes into: kept until the end.
  const cli::Runner map = cli::add_map_command(app);
  const cli::Runner drape = cli::add_drape_command(app);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 parses from the back
  try {
    cli::refuse_empty_arguments(words);  // as main() does
    app.parse(reversed);
  } catch (const CLI::Error& e) {
    return e.what();
  } catch (const cli::UsageError& e) {
    return e.what();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> all = {
      {"mapping_xml", mapping_xml},
      {"cloth", cloth},
      {"pattern_json", pattern_json},
      {"garmentcode", garmentcode},
      {"dxf", dxf},
      {"mesh", mesh},
      {"image", image},
      {"cli_args", cli_args},
  };
  return all;
}

}  // namespace toile::fuzz
