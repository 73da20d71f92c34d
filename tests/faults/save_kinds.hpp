#pragma once
// Every kind of file the core library saves, each in two versions that
// differ in content and in length, for the fault and target tests.

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/mapping/sample_scene.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/pattern/cloth_format.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace toile::test {

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// One kind of document: saves version 0 or 1 of itself to a path.
struct SaveKind {
  const char* name;
  const char* file;
  std::function<void(int version, const std::filesystem::path&)> save;
};

inline NamedMesh grid_mesh_of_side(int n) {
  NamedMesh grid;
  grid.name = "garment";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.mesh.positions.emplace_back(i, j, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      grid.mesh.triangles.push_back({a, a + 1, a + n + 2});
      grid.mesh.triangles.push_back({a, a + n + 2, a + n + 1});
    }
  return grid;
}

inline std::vector<SaveKind> save_kinds() {
  namespace fs = std::filesystem;
  return {
      {"text", "notes.txt",
       [](int version, const fs::path& p) {
         write_file_atomically(p, version == 0 ? "short\n" : std::string(5000, 'x') + "\n");
       }},
      {"mapping document", "doc.xml",
       [](int version, const fs::path& p) {
         MappingDocument doc = make_sample_scene().document;
         doc.regions[0].name = version == 0 ? "dress" : "dress-with-a-much-longer-name";
         if (version == 1) doc.regions.push_back(doc.regions[0]);
         save_mapping_document(doc, p);
       }},
      {"pattern JSON", "pattern.json",
       [](int version, const fs::path& p) {
         Pattern pattern;
         pattern.garments = {make_sample_garment(version == 0 ? "straight_skirt" : "tshirt")};
         save_pattern_json(pattern, p);
       }},
      {".cloth", "garment.cloth",
       [](int version, const fs::path& p) {
         ClothFile file;
         file.grid_cm = 2;
         file.garments = {
             garment_to_cloth(make_sample_garment(version == 0 ? "aline_skirt" : "tshirt"), 2)};
         file.workspace_width = file.workspace_height = 100;
         save_cloth(file, p);
       }},
      {"glTF binary", "dressed.glb",
       [](int version, const fs::path& p) {
         const NamedMesh grid = grid_mesh_of_side(version == 0 ? 20 : 60);
         write_glb(p, {&grid, 1});
       }},
      {"OBJ", "dressed.obj",
       [](int version, const fs::path& p) {
         const NamedMesh grid = grid_mesh_of_side(version == 0 ? 10 : 30);
         write_obj(p, {&grid, 1});
       }},
      {"PNG image", "result.png",
       [](int version, const fs::path& p) {
         cv::Mat image(version == 0 ? 16 : 200, 120, CV_8UC3);
         cv::RNG noise(7);  // the same pixels in every process
         noise.fill(image, cv::RNG::UNIFORM, 0, 256);
         save_image(p, image);
       }},
  };
}

}  // namespace toile::test
