#include "toile/catalog/references.hpp"

#include <string>

#include "toile/error.hpp"

namespace toile::catalog {

Item referenced_item(const Catalog& catalog, std::string_view text, Kind kind) {
  const std::optional<ItemRef> ref = parse_item_ref(text);
  if (!ref) throw InputError(std::string(text) + ": not a catalog reference (KIND:NAME)");
  if (ref->kind != kind) {
    throw InputError(std::string(text) + ": names a " + std::string(to_string(ref->kind)) +
                     ", expected a " + std::string(to_string(kind)));
  }
  return resolve_item(catalog, text);
}

std::filesystem::path referenced_file(const Catalog& catalog, std::string_view text, Kind kind) {
  const Item item = referenced_item(catalog, text, kind);
  if (!item.file) {
    throw InputError(std::string(text) +
                     ": has no file (a built-in fabric); give a fabric with an image");
  }
  return std::filesystem::absolute(catalog.file_path(*item.file));
}

FabricRef resolve_fabric_ref(const Catalog& catalog, const FabricRef& fabric) {
  if (!parse_item_ref(fabric.href)) return fabric;
  const Item item = referenced_item(catalog, fabric.href, Kind::kFabric);
  const FabricData& data = *item.fabric;
  FabricRef out = fabric;
  if (!data.procedural.empty()) {
    if (fabric.ppcm || fabric.repeat_cm) {
      throw InputError(fabric.href + ": a procedural fabric (" + data.procedural +
                       ") gives its scale in its spec, not by ppcm or repeat-cm");
    }
    out.href.clear();
    out.procedural = data.procedural;
    return out;
  }
  if (!item.file) {
    throw InputError(fabric.href +
                     ": has no image (a physical preset); add one with `toile catalog "
                     "add-fabric FILE --preset " +
                     item.name + "`");
  }
  out.href = std::filesystem::absolute(catalog.file_path(*item.file)).string();
  if (!fabric.ppcm && !fabric.repeat_cm) {
    out.ppcm = data.ppcm;
    if (data.repeat) out.repeat_cm = cv::Point2d(data.repeat->width_cm, data.repeat->height_cm);
  }
  return out;
}

}  // namespace toile::catalog
