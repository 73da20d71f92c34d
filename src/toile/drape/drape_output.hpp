#pragma once
// What `toile drape` writes: the dressed body as glTF binary (body and
// garment as separate meshes), as OBJ in the body file's own axes, and the
// report as JSON (docs/formats/drape-report.md).

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "toile/drape/body.hpp"
#include "toile/drape/drape.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/render/scene_renderer.hpp"
#include "toile/sim/cloth_model.hpp"

namespace toile {

/// The draped garment as a mesh: one vertex per particle and piece, so each
/// piece keeps its own uv (m of fabric: the piece's point in cm / 100, v
/// along the grain) and seams are uv seams; normals from the welded cloth,
/// so shading runs smoothly across seams. Double-sided. With
/// `particle_of_vertex`, also each vertex's particle (to colour a fit map).
NamedMesh garment_mesh(const ClothModel& cloth, std::vector<int>* particle_of_vertex = nullptr);

/// The body as a mesh, with its vertex normals.
NamedMesh body_mesh(const DrapeBody& body);

/// A mesh as the renderer draws it: a double-sided (cloth) mesh matte and
/// lit on both faces, any other with the renderer's default material.
render::SceneMesh scene_mesh(const NamedMesh& named);

/// The garments a body wears, inner first, as meshes (garment_mesh): one
/// `garment`, or several `garment_1` (the innermost), `garment_2`, …, each in
/// its own colour. With `particle_of_vertex`, also each mesh's vertices'
/// particles (garment_mesh).
std::vector<NamedMesh> garment_meshes(const std::vector<const ClothModel*>& cloths,
                                      std::vector<std::vector<int>>* particle_of_vertex = nullptr);

/// Writes the body and its garments (garment_meshes) as glTF binary
/// (simulation frame: metres, y up, as glTF wants). Atomic; OutputError on
/// failure.
void write_drape_glb(const std::filesystem::path& file, const DrapeBody& body,
                     const std::vector<const ClothModel*>& cloths);

/// Writes objects `body` and its garments (garment_meshes) as OBJ, in
/// metres, in the body file's own axes. Atomic; OutputError on failure.
void write_drape_obj(const std::filesystem::path& file, const DrapeBody& body,
                     const std::vector<const ClothModel*>& cloths);

/// The report as JSON (docs/formats/drape-report.md).
nlohmann::json drape_report_json(const DrapeReport& report);

/// "ok", "failed", or "unchecked" (the run stopped before draping).
std::string_view verdict_name(const DrapeReport& report);

}  // namespace toile
