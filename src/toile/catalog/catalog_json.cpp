#include "toile/catalog/catalog_json.hpp"

#include "toile/error.hpp"

namespace toile::catalog {
namespace {

nlohmann::json handle_json(const ItemHandle& h) {
  return {{"id", h.id}, {"kind", to_string(h.kind)}, {"name", h.name}};
}

nlohmann::json fabric_json(const FabricData& f) {
  const FabricProperties& p = f.physics;
  nlohmann::json j = {
      {"procedural", f.procedural},
      {"ppcm", f.ppcm ? nlohmann::json(*f.ppcm) : nlohmann::json()},
      {"repeat_cm",
       f.repeat ? nlohmann::json({f.repeat->width_cm, f.repeat->height_cm}) : nlohmann::json()},
      {"grain_deg", f.grain_deg},
      {"composition", f.composition},
      {"areal_density", p.areal_density},
      {"stretch_warp", p.stretch_warp},
      {"stretch_weft", p.stretch_weft},
      {"shear", p.shear},
      {"bending", p.bending},
      {"damping", p.damping},
      {"friction", p.friction},
      {"thickness", p.thickness},
  };
  return j;
}

// A field of `j` of the JSON type `T`, or `fallback` when absent.
template <class T>
T field(const nlohmann::json& j, const char* key, T fallback, const std::string& where) {
  if (!j.contains(key) || j[key].is_null()) return fallback;
  try {
    return j[key].get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(where + ": '" + key + "' has the wrong type");
  }
}

}  // namespace

nlohmann::json item_to_json(const Item& item) {
  nlohmann::json j = {
      {"id", item.id},
      {"kind", to_string(item.kind)},
      {"name", item.name},
      {"title", item.title},
      {"tags", item.tags},
      {"file", item.file ? nlohmann::json({{"hash", item.file->hash},
                                           {"ext", item.file->ext},
                                           {"bytes", item.file->bytes}})
                         : nlohmann::json()},
      {"width", item.width},
      {"height", item.height},
      {"source", item.source},
      {"created", item.created},
  };
  if (item.fabric) j["fabric"] = fabric_json(*item.fabric);
  if (item.style) {
    nlohmann::json pieces = nlohmann::json::array();
    for (const StylePiece& p : item.style->pieces) {
      pieces.push_back({{"garment", p.garment},
                        {"piece", p.piece},
                        {"width_cm", p.width_cm},
                        {"height_cm", p.height_cm},
                        {"area_cm2", p.area_cm2}});
    }
    j["style"] = {{"format", item.style->format}, {"pieces", pieces}};
  }
  if (item.document) {
    nlohmann::json inputs = nlohmann::json::array();
    for (const DocumentInput& in : item.document->inputs) {
      nlohmann::json h = handle_json(in.item);
      h["role"] = in.role;
      inputs.push_back(h);
    }
    j["document"] = {{"type", item.document->type}, {"inputs", inputs}};
  }
  nlohmann::json used_by = nlohmann::json::array();
  for (const ItemHandle& h : item.used_by) used_by.push_back(handle_json(h));
  j["used_by"] = used_by;
  return j;
}

ItemMetadata metadata_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  ItemMetadata m;
  if (const auto kind = field<std::string>(j, "kind", "", where); !kind.empty()) {
    m.kind = parse_kind(kind);
  }
  m.options.name = field<std::string>(j, "name", "", where);
  m.options.title = field<std::string>(j, "title", "", where);
  m.options.tags = field<std::vector<std::string>>(j, "tags", {}, where);
  if (!j.contains("fabric")) return m;
  const nlohmann::json& f = j["fabric"];
  if (!f.is_object()) throw InputError(where + ": 'fabric' must be an object");
  FabricData& d = m.fabric;
  d.procedural = field<std::string>(f, "procedural", "", where);
  if (f.contains("ppcm") && !f["ppcm"].is_null()) d.ppcm = field<double>(f, "ppcm", 0, where);
  const auto repeat = field<std::vector<double>>(f, "repeat_cm", {}, where);
  if (repeat.size() == 2) d.repeat = RepeatSize{repeat[0], repeat[1]};
  if (!repeat.empty() && repeat.size() != 2) {
    throw InputError(where + ": 'repeat_cm' must be [width, height]");
  }
  d.grain_deg = field<double>(f, "grain_deg", 0, where);
  d.composition = field<std::string>(f, "composition", "", where);
  FabricProperties& p = d.physics;
  p.areal_density = field<double>(f, "areal_density", p.areal_density, where);
  p.stretch_warp = field<double>(f, "stretch_warp", p.stretch_warp, where);
  p.stretch_weft = field<double>(f, "stretch_weft", p.stretch_weft, where);
  p.shear = field<double>(f, "shear", p.shear, where);
  p.bending = field<double>(f, "bending", p.bending, where);
  p.damping = field<double>(f, "damping", p.damping, where);
  p.friction = field<double>(f, "friction", p.friction, where);
  p.thickness = field<double>(f, "thickness", p.thickness, where);
  return m;
}

}  // namespace toile::catalog
