// `fuzz_seeds DIR`: writes the seed inputs that come from the program
// itself into DIR/<entry>/ (scripts/fuzz adds the files of data/ and
// ../shared/data): the sample mapping document, a small OBJ and glTF
// binary, small images in every format the catalog takes, and command lines.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "toile/mapping/sample_scene.hpp"
#include "toile/mesh/mesh_io.hpp"
#include "toile/pattern/dxf_aama.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  const fs::path dir = argv[1];
  const toile::SampleScene scene = toile::make_sample_scene();
  write(dir / "mapping_xml" / "sample.xml", toile::mapping_document_to_xml(scene.document));

  toile::NamedMesh box;
  box.name = "box";
  box.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  box.mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  fs::create_directories(dir / "mesh");
  toile::write_obj(dir / "mesh" / "box.obj", {&box, 1});
  toile::write_glb(dir / "mesh" / "box.glb", {&box, 1});

  for (const std::string& name : toile::sample_garment_names()) {
    write(dir / "dxf" / (name + ".dxf"), toile::dxf_aama_text({toile::make_sample_garment(name)}));
  }

  fs::create_directories(dir / "image");
  cv::Mat small;
  cv::resize(scene.photo, small, {24, 32});
  for (const char* ext : {".png", ".jpg", ".bmp", ".tif", ".webp"}) {
    cv::imwrite((dir / "image" / (std::string("photo") + ext)).string(), small);
  }

  const std::vector<std::vector<std::string>> command_lines = {
      {"map", "--photo", "p.png", "--fabric", "procedural:plaid", "-o", "x.png"},
      {"map", "doc.xml", "-o", "x.png", "--px-per-cm", "3.5"},
      {"drape", "--avatar", "women-38", "--grid", "2", "--renders", "views"},
      {"drape", "--body", "b.obj", "--units", "cm", "--up", "z", "--solver", "explicit", "-q"},
  };
  for (std::size_t i = 0; i < command_lines.size(); ++i) {
    std::string joined;  // NUL-separated, as fuzz::cli_args reads them
    for (const std::string& word : command_lines[i]) joined += word + '\0';
    joined.pop_back();
    write(dir / "cli_args" / ("line" + std::to_string(i)), joined);
  }
  return 0;
}
