#include "toile/pattern/pattern_file.hpp"

#include <algorithm>
#include <limits>

#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/pattern/dxf_aama.hpp"
#include "toile/pattern/freesewing.hpp"
#include "toile/pattern/garmentcode.hpp"
#include "toile/pattern/pattern_json.hpp"

namespace toile {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void list_sizes(PatternFile& f) {
  for (const Garment& g : f.pattern.garments) {
    if (!g.size.empty() && std::find(f.sizes.begin(), f.sizes.end(), g.size) == f.sizes.end()) {
      f.sizes.push_back(g.size);
    }
  }
}

}  // namespace

void PatternFile::keep_size(const std::string& size, const std::string& file) {
  if (sizes.empty() && size.empty()) return;
  const std::string& wanted = !size.empty() ? size
                              : std::find(sizes.begin(), sizes.end(), sample_size) != sizes.end()
                                  ? sample_size
                                  : sizes.front();
  if (std::find(sizes.begin(), sizes.end(), wanted) == sizes.end()) {
    std::string have;
    for (const std::string& s : sizes) have += (have.empty() ? "" : ", ") + s;
    throw InputError(file + ": no size '" + wanted + "' (" +
                     (have.empty() ? "the file has no sizes" : "the file has " + have) + ")");
  }
  const std::string keep = wanted;  // `wanted` may refer into `sizes`
  std::erase_if(pattern.garments, [&](const Garment& g) { return g.size != keep; });
  sizes = {keep};
}

PatternFile load_pattern_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string ext = lower(path.extension().string());
  if (ext == ".dxf") {
    DxfPattern dxf = load_dxf_aama(path);
    PatternFile f{{std::move(dxf.sizes)}, std::nullopt, {}, dxf.sample_size, dxf.notes};
    list_sizes(f);
    return f;
  }
  if (ext == ".cloth") {
    PatternFile f{{}, load_cloth(path), {}, {}, {}};
    for (const ClothGarment& g : f.cloth->garments) {
      try {
        f.pattern.garments.push_back(cloth_to_garment(g, f.cloth->grid_cm));
        // As the JSON readers do: structure checked, seam lengths left to check_seam().
        validate_garment(f.pattern.garments.back(), std::numeric_limits<double>::infinity());
      } catch (const InputError& e) {
        throw InputError(name + ": " + e.what());
      }
    }
    list_sizes(f);
    return f;
  }
  if (ext == ".svg") {  // FreeSewing's, read with the parts file beside it
    PatternFile f{{}, std::nullopt, {}, {}, {}};
    f.pattern = load_freesewing(path, &f.notes);
    list_sizes(f);
    return f;
  }
  if (ext != ".json") {
    throw InputError(name + ": unknown pattern format '" + ext +
                     "' (use .cloth, .json, .dxf or a FreeSewing .svg)");
  }
  const std::string text = read_file(path);
  if (looks_like_freesewing(text)) {
    PatternFile f{{}, std::nullopt, {}, {}, {}};
    f.pattern = load_freesewing(path, &f.notes);
    list_sizes(f);
    return f;
  }
  PatternFile f{looks_like_garmentcode(text) ? import_garmentcode(text, name)
                                             : parse_pattern_json(text, name),
                std::nullopt,
                {},
                {},
                {}};
  list_sizes(f);
  return f;
}

}  // namespace toile
