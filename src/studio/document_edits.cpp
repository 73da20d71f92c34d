#include "studio/document_edits.hpp"

#include <algorithm>

#include "toile/catalog/catalog.hpp"

namespace fs = std::filesystem;

namespace toile::studio {

ControlMesh mesh_over_region(const RegionShape& shape, float feather_px, int rows, int cols) {
  const cv::Rect2f b = polygon_bounds(shape.outline);
  const float grow = 3.0f * feather_px + 1.0f;
  return make_control_mesh(
      cv::Rect2f(b.x - grow, b.y - grow, b.width + 2 * grow, b.height + 2 * grow), rows, cols);
}

RegionSpec make_region(const Polygon& outline, const std::string& name, cv::Size photo_size,
                       const std::string& fabric_id, cv::Vec3b color) {
  RegionSpec r;
  r.name = name;
  r.shape.outline = outline;
  r.feather_px = 0.8f;
  if (fabric_id.empty()) {
    r.color = color;
  } else {
    r.fabric_id = fabric_id;
  }
  r.placement.px_per_cm = std::max(photo_size.height, 1) / 200.0;
  r.shading.mode = ShadingMode::kRatio;
  r.shading.gloss = 0.2f;
  regenerate_mesh(r, kDefaultMeshRows, kDefaultMeshCols);
  return r;
}

std::string unused_region_name(const MappingDocument& doc) {
  for (std::size_t n = doc.regions.size() + 1;; ++n) {
    const std::string name = "region " + std::to_string(n);
    if (std::none_of(doc.regions.begin(), doc.regions.end(),
                     [&](const RegionSpec& r) { return r.name == name; })) {
      return name;
    }
  }
}

std::string add_fabric(MappingDocument& doc, FabricRef ref) {
  for (const FabricRef& f : doc.fabrics) {
    FabricRef same = ref;
    same.id = f.id;
    if (same == f) return f.id;
  }
  const std::string base = ref.id.empty() ? "fabric" : ref.id;
  std::string id = base;
  for (int n = 2; doc.find_fabric(id) != nullptr; ++n) id = base + "-" + std::to_string(n);
  ref.id = id;
  doc.fabrics.push_back(std::move(ref));
  return id;
}

void set_outline(RegionSpec& region, const Polygon& outline) {
  const bool undeformed = region.source_mesh == region.dest_mesh;
  region.shape.outline = outline;
  if (undeformed) regenerate_mesh(region, region.source_mesh.rows, region.source_mesh.cols);
}

void regenerate_mesh(RegionSpec& region, int rows, int cols) {
  region.source_mesh = mesh_over_region(region.shape, region.feather_px, rows, cols);
  region.dest_mesh = region.source_mesh;
}

namespace {
std::string rebase(const std::string& href, const fs::path& from_dir, const fs::path& to_dir) {
  if (href.empty() || catalog::parse_item_ref(href)) return href;
  const fs::path absolute = fs::absolute(from_dir / href).lexically_normal();
  if (to_dir.empty()) return absolute.generic_string();
  return absolute.lexically_relative(fs::absolute(to_dir).lexically_normal()).generic_string();
}
}  // namespace

void rebase_hrefs(MappingDocument& doc, const fs::path& from_dir, const fs::path& to_dir) {
  doc.photo_href = rebase(doc.photo_href, from_dir, to_dir);
  for (FabricRef& f : doc.fabrics) f.href = rebase(f.href, from_dir, to_dir);
}

int region_at(const MappingDocument& doc, cv::Point2f p) {
  for (int i = static_cast<int>(doc.regions.size()) - 1; i >= 0; --i) {
    const RegionShape& s = doc.regions[static_cast<std::size_t>(i)].shape;
    if (!point_in_polygon(s.outline, p)) continue;
    const bool in_hole = std::any_of(s.holes.begin(), s.holes.end(),
                                     [&](const Polygon& h) { return point_in_polygon(h, p); });
    if (!in_hole) return i;
  }
  return -1;
}

}  // namespace toile::studio
