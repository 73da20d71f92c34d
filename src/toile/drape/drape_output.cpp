#include "toile/drape/drape_output.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>

namespace toile {
namespace {

// Colours (linear RGB): a warm grey body, a deep teal garment, far apart in
// hue and lightness so the garment reads against the body in any view; the
// layers over it in a dark wine, then an ochre, a slate blue and a moss.
const Eigen::Vector4d kBodyColour(0.62, 0.55, 0.50, 1.0);
const Eigen::Vector4d kGarmentColour(0.05, 0.22, 0.30, 1.0);
const Eigen::Vector4d kLayerColours[] = {kGarmentColour,
                                         {0.30, 0.04, 0.07, 1.0},
                                         {0.45, 0.30, 0.05, 1.0},
                                         {0.12, 0.14, 0.32, 1.0},
                                         {0.14, 0.22, 0.06, 1.0}};

NamedMesh in_file_axes(NamedMesh mesh, const Eigen::Matrix3d& to_file_axes) {
  for (Eigen::Vector3d& p : mesh.mesh.positions) p = to_file_axes * p;
  for (Eigen::Vector3d& n : mesh.mesh.normals) n = to_file_axes * n;
  return mesh;
}

}  // namespace

NamedMesh garment_mesh(const ClothModel& cloth, std::vector<int>* particle_of_vertex) {
  if (particle_of_vertex) particle_of_vertex->clear();
  const std::vector<Eigen::Vector3d> normals = vertex_normals(cloth_surface(cloth));

  NamedMesh out;
  out.name = "garment";
  out.base_colour = kGarmentColour;
  out.double_sided = true;
  // One vertex per (particle, uv): a particle welded from two pieces has
  // each piece's uv in that piece's triangles.
  std::map<std::tuple<int, double, double>, int> vertex_of;
  for (const Triangle& t : cloth.triangles) {
    std::array<int, 3> corners{};
    for (int k = 0; k < 3; ++k) {
      const int particle = t.v[static_cast<std::size_t>(k)];
      const Eigen::Vector2d& uv = t.uv_cm[static_cast<std::size_t>(k)];
      const auto [it, added] =
          vertex_of.try_emplace({particle, uv.x(), uv.y()}, out.mesh.vertex_count());
      if (added) {
        out.mesh.positions.push_back(cloth.positions[static_cast<std::size_t>(particle)]);
        out.mesh.normals.push_back(normals[static_cast<std::size_t>(particle)]);
        out.mesh.uvs.push_back(0.01 * uv);
        if (particle_of_vertex) particle_of_vertex->push_back(particle);
      }
      corners[static_cast<std::size_t>(k)] = it->second;
    }
    out.mesh.triangles.push_back(corners);
  }
  return out;
}

render::SceneMesh scene_mesh(const NamedMesh& named) {
  render::SceneMesh out;
  for (const Eigen::Vector3d& p : named.mesh.positions) {
    for (int k = 0; k < 3; ++k) out.positions.push_back(static_cast<float>(p[k]));
  }
  for (const Eigen::Vector3d& n : named.mesh.normals) {
    for (int k = 0; k < 3; ++k) out.normals.push_back(static_cast<float>(n[k]));
  }
  for (const auto& t : named.mesh.triangles) {
    for (int v : t) out.indices.push_back(static_cast<std::uint32_t>(v));
  }
  out.base_color = named.base_colour.head<3>().cast<float>();
  out.two_sided = named.double_sided;
  if (named.double_sided) {  // cloth: matte
    out.shininess = 8.0f;
    out.specular = 0.05f;
  }
  return out;
}

NamedMesh body_mesh(const DrapeBody& body) {
  NamedMesh out;
  out.name = "body";
  out.base_colour = kBodyColour;
  out.mesh.positions = body.mesh.positions;
  out.mesh.triangles = body.mesh.triangles;
  out.mesh.normals = body.mesh.normals.empty() ? vertex_normals(body.mesh) : body.mesh.normals;
  return out;
}

std::vector<NamedMesh> garment_meshes(const std::vector<const ClothModel*>& cloths,
                                      std::vector<std::vector<int>>* particle_of_vertex) {
  std::vector<NamedMesh> meshes;
  if (particle_of_vertex) particle_of_vertex->assign(cloths.size(), {});
  for (std::size_t i = 0; i < cloths.size(); ++i) {
    meshes.push_back(
        garment_mesh(*cloths[i], particle_of_vertex ? &(*particle_of_vertex)[i] : nullptr));
    if (cloths.size() == 1) break;
    meshes.back().name = "garment_" + std::to_string(i + 1);
    meshes.back().base_colour = kLayerColours[i % std::size(kLayerColours)];
  }
  return meshes;
}

void write_drape_glb(const std::filesystem::path& file, const DrapeBody& body,
                     const std::vector<const ClothModel*>& cloths) {
  std::vector<NamedMesh> meshes = garment_meshes(cloths);
  meshes.insert(meshes.begin(), body_mesh(body));
  write_glb(file, meshes);
}

void write_drape_obj(const std::filesystem::path& file, const DrapeBody& body,
                     const std::vector<const ClothModel*>& cloths) {
  std::vector<NamedMesh> meshes = garment_meshes(cloths);
  meshes.insert(meshes.begin(), body_mesh(body));
  for (NamedMesh& mesh : meshes) mesh = in_file_axes(std::move(mesh), body.to_file_axes);
  write_obj(file, meshes);
}

namespace {

nlohmann::json quality_json(const DrapeQuality& q) {
  nlohmann::json limbs = nlohmann::json::array();
  for (const LimbCoverage& l : q.limbs) {
    limbs.push_back({{"part", body_part_name(l.part)},
                     {"pieces", l.pieces},
                     {"coverage", l.coverage},
                     {"slices", l.slices}});
  }
  return {{"holes", q.holes()},
          {"boundary_loops", q.boundary_loops},
          {"pattern_openings", q.pattern_openings},
          {"uncovered_patches", q.uncovered_patches},
          {"uncovered_area_cm2", q.uncovered_area_cm2},
          {"free_edge_cm", q.free_edge_cm},
          {"pattern_free_edge_cm", q.pattern_free_edge_cm},
          {"non_manifold_edges", q.non_manifold_edges},
          {"degenerate_triangles", q.degenerate_triangles},
          {"folded_edges", q.folded_edges},
          {"self_intersections", q.self_intersections},
          {"seam_gap_after_merge_mm", q.seam_gap_after_merge_mm},
          {"widest_seam_after_merge", q.widest_seam_after_merge},
          {"particles_below_floor", q.particles_below_floor},
          {"limbs", limbs}};
}

}  // namespace

std::string_view verdict_name(const DrapeReport& r) {
  return !r.verdict ? "unchecked" : r.verdict->ok ? "ok" : "failed";
}

nlohmann::json drape_report_json(const DrapeReport& r) {
  nlohmann::json parts = nlohmann::json::array();
  for (const BodyPart p : r.piece_parts) parts.push_back(body_part_name(p));
  nlohmann::json gathered = nlohmann::json::array();
  for (const GatheredSeam& g : r.gathered_seams) {
    gathered.push_back({{"name", g.name},
                        {"length_a_cm", g.length_a_cm},
                        {"length_b_cm", g.length_b_cm},
                        {"ratio", g.ratio}});
  }
  return {{"verdict", verdict_name(r)},
          {"verdict_reasons", r.verdict ? r.verdict->reasons : std::vector<std::string>{}},
          {"particles", r.particles},
          {"springs", r.springs},
          {"body_triangles", r.body_triangles},
          {"seconds_total", r.seconds_total},
          {"seconds_sewing", r.seconds_sewing},
          {"seconds_settle", r.seconds_settle},
          {"steps", r.sewing_steps + r.settle_steps},
          {"sewing_steps", r.sewing_steps},
          {"settle_steps", r.settle_steps},
          {"sewn", r.sewn},
          {"at_rest", r.at_rest},
          {"cancelled", r.cancelled},
          {"seam_gap_max_mm", r.seam_gap_max_mm},
          {"penetrating_particles", r.penetrating_particles},
          {"penetration_max_mm", r.penetration_max_mm},
          {"strain_max", r.strain_max},
          {"strain_p99", r.strain_p99},
          {"max_speed_m_per_s", r.max_speed},
          {"collision_tests", r.collision_tests},
          {"collision_queries", r.collision_queries},
          {"self_collision_from_step", r.self_collision_from_step},
          {"crossings_with_layers_below", r.crossings_with_layers_below},
          {"particles_under_layers_below", r.particles_under_layers_below},
          {"used_pattern_placement", r.used_pattern_placement},
          {"piece_parts", parts},
          {"gathered_seams", gathered},
          {"quality", r.quality.measured ? quality_json(r.quality) : nlohmann::json(nullptr)},
          {"notes", r.notes}};
}

}  // namespace toile
