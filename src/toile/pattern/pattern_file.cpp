#include "toile/pattern/pattern_file.hpp"

#include <limits>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/pattern_json.hpp"

namespace toile {

PatternFile load_pattern_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string ext = path.extension().string();
  if (ext == ".cloth") {
    PatternFile f{{}, load_cloth(path)};
    for (const ClothGarment& g : f.cloth->garments) {
      try {
        f.pattern.garments.push_back(cloth_to_garment(g, f.cloth->grid_cm));
        // As the JSON readers do: structure checked, seam lengths left to check_seam().
        validate_garment(f.pattern.garments.back(), std::numeric_limits<double>::infinity());
      } catch (const InputError& e) {
        throw InputError(name + ": " + e.what());
      }
    }
    return f;
  }
  if (ext != ".json") {
    throw InputError(name + ": unknown pattern format '" + ext + "' (use .cloth or .json)");
  }
  const std::string text = read_file(path);
  return {looks_like_garmentcode(text) ? import_garmentcode(text, name)
                                       : parse_pattern_json(text, name),
          std::nullopt};
}

}  // namespace toile
