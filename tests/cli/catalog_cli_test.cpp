// `toile catalog`, and catalog references in `toile map` and `toile drape`,
// run as a user would. Every run names a catalog in a temporary folder
// (--catalog or the environment), never the user's own.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"
#include "toile/sim/fabric_properties.hpp"

namespace fs = std::filesystem;

namespace toile {
namespace {

using Result = test::CommandResult;  // output: stdout and stderr

// Runs `toile ARGS` with `env` (assignments, `env -u NAME` words) before it.
Result toile(const std::string& args, const std::string& env = "") {
  return test::run_command("env " + env + " " + TOILE_CLI + " " + args + " 2>&1");
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class CatalogCli : public ::testing::Test {
 protected:
  // `toile catalog SUB… --catalog DIR`.
  Result catalog(const std::string& args) {
    return toile("catalog " + args + " --catalog " + (dir_ / "cat").string());
  }
  nlohmann::json catalog_json(const std::string& args) {
    const Result r = catalog(args + " --json");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
    return nlohmann::json::parse(r.output);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string image(const std::string& name, int value) const {
    save_image(dir_ / name, cv::Mat(24, 32, CV_8UC3, cv::Scalar(value, 255 - value, 128)));
    return path(name);
  }

  test::TempDir dir_;
};

TEST_F(CatalogCli, AddsListsShowsSearchesAndRemoves) {
  // A --tag before the file leaves the file to be the file.
  EXPECT_TRUE(has(catalog("add-photo --tag front " + image("model.png", 10) +
                          " --title 'Studio look' --tag side")
                      .output,
                  "added photo 'model' (#10)"));  // after the nine built-in fabrics
  const nlohmann::json added =
      catalog_json("add-fabric " + image("blue.png", 200) +
                   " --ppcm 20 --preset denim --composition '98% cotton' --tag indigo");
  EXPECT_TRUE(added["added"].get<bool>());
  const nlohmann::json& fabric = added["item"];
  EXPECT_EQ(fabric["kind"], "fabric");
  EXPECT_EQ(fabric["fabric"]["ppcm"], 20.0);
  EXPECT_EQ(fabric["fabric"]["stretch_weft"], fabric_preset("denim").stretch_weft);
  EXPECT_EQ(fabric["fabric"]["composition"], "98% cotton");
  EXPECT_EQ(fabric["width"], 32);
  EXPECT_TRUE(fs::exists(fabric["path"].get<std::string>()));
  // The same image again is stored once.
  EXPECT_FALSE(catalog_json("add-fabric " + path("blue.png"))["added"].get<bool>());

  // Aligned columns: each header starts where its column's cells start.
  const Result list = catalog("list --kind photo");
  ASSERT_EQ(list.code, 0) << list.output;
  const std::string header = list.output.substr(0, list.output.find('\n'));
  const std::string row = list.output.substr(header.size() + 1);
  EXPECT_EQ(row.find("model"), header.find("NAME")) << list.output;
  EXPECT_EQ(row.find("32x24"), header.find("SIZE")) << list.output;
  EXPECT_EQ(row.find("Studio look"), header.find("TITLE")) << list.output;
  EXPECT_EQ(catalog_json("list").size(), 11u);
  EXPECT_EQ(catalog_json("list --kind fabric --tag indigo").size(), 1u);

  const nlohmann::json found = catalog_json("search cott indi");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0]["name"], "blue");
  const nlohmann::json shown = catalog_json("show photo:model");
  EXPECT_EQ(shown["title"], "Studio look");
  EXPECT_EQ(shown["tags"], nlohmann::json({"front", "side"}));
  EXPECT_TRUE(fs::exists(shown["thumbnail"].get<std::string>()));
  EXPECT_TRUE(has(catalog("show blue").output, "composition  98% cotton"));

  EXPECT_TRUE(has(catalog("remove model").output, "removed photo 'model'"));
  const Result gone = catalog("show model");
  EXPECT_EQ(gone.code, 1);
  EXPECT_TRUE(has(gone.output, "no item named 'model'")) << gone.output;
  EXPECT_EQ(catalog("list --kind shoe").code, 2);
}

TEST_F(CatalogCli, TheEnvironmentChoosesTheCatalog) {
  const std::string photo = image("p.png", 1);
  const fs::path own = dir_ / "own";
  ASSERT_EQ(toile("catalog add-photo " + photo, "TOILE_CATALOG=" + own.string()).code, 0);
  EXPECT_TRUE(fs::exists(own / "catalog.db"));
  const std::string xdg = "-u TOILE_CATALOG XDG_DATA_HOME=" + path("data") + " HOME=" + path("h");
  ASSERT_EQ(toile("catalog add-photo " + photo, xdg).code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "data" / "toile" / "catalog.db"));
  ASSERT_EQ(toile("catalog list", "-u TOILE_CATALOG -u XDG_DATA_HOME HOME=" + path("h")).code, 0);
  EXPECT_TRUE(fs::exists(dir_ / "h" / ".local" / "share" / "toile" / "catalog.db"));
  // --catalog wins over the environment.
  ASSERT_EQ(toile("catalog list --catalog " + path("flag"), "TOILE_CATALOG=" + own.string()).code,
            0);
  EXPECT_TRUE(fs::exists(dir_ / "flag" / "catalog.db"));
}

TEST_F(CatalogCli, BadImagesExitWithOneAndStoreNothing) {
  const std::string png = read_file(image("whole.png", 7));
  write_file_atomically(dir_ / "cut.png", png.substr(0, png.size() / 2));
  std::ofstream(dir_ / "words.jpg") << "not a photo at all";
  for (const std::string name : {"cut.png", "words.jpg"}) {
    const Result r = catalog("add-photo " + path(name));
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_TRUE(has(r.output, path(name))) << r.output;
    EXPECT_TRUE(has(r.output, "not a readable image")) << r.output;
  }
  EXPECT_EQ(catalog_json("list --kind photo").size(), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "cat" / "files"));
}

TEST_F(CatalogCli, CheckRepairExportAndImport) {
  catalog("add-fabric " + image("a.png", 3) + " --repeat-cm 8,6 --tag wool");
  EXPECT_TRUE(has(catalog("check").output, "ok"));
  // A file no row names, as a killed add leaves one.
  const fs::path orphan = dir_ / "cat" / "files" / "00" / (std::string(64, '0') + ".png");
  fs::create_directories(orphan.parent_path());
  fs::copy_file(path("a.png"), orphan);
  const Result found = catalog("check");
  EXPECT_EQ(found.code, 1);
  EXPECT_TRUE(has(found.output, "orphan file: " + orphan.string())) << found.output;
  EXPECT_TRUE(has(found.output, "run toile catalog check --repair")) << found.output;
  const nlohmann::json repaired = catalog_json("check --repair");
  EXPECT_TRUE(repaired["clean"].get<bool>());
  EXPECT_EQ(repaired["orphan_files"][0], orphan.string());
  EXPECT_FALSE(fs::exists(orphan));
  EXPECT_EQ(catalog("check").code, 0);

  const nlohmann::json exported = catalog_json("export a " + path("out"));
  ASSERT_EQ(exported["files"].size(), 2u);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a.png"));
  const Result imported = toile("catalog import " + path("out") + " --json --catalog " + path("b"));
  ASSERT_EQ(imported.code, 0) << imported.output;
  const nlohmann::json item = nlohmann::json::parse(imported.output)["added"][0]["item"];
  EXPECT_EQ(item["name"], "a");
  EXPECT_EQ(item["fabric"]["repeat_cm"], nlohmann::json({8.0, 6.0}));
  EXPECT_EQ(item["tags"], nlohmann::json({"wool"}));
}

TEST_F(CatalogCli, MapAndDrapeTakeCatalogReferences) {
  TOILE_SKIP_UNDER_SANITIZERS("a whole drape through the CLI");
  save_image(dir_ / "photo.png", make_sample_scene().photo);
  catalog("add-photo " + path("photo.png") + " --name model");
  save_image(dir_ / "swatch.png", make_procedural_fabric("twill").bgr);
  catalog("add-fabric " + path("swatch.png") + " --ppcm 25 --preset silk_charmeuse --name silky");
  const std::string region = " --region '250,450 520,450 540,790 230,790' --mesh 3x3";
  const std::string cat = " --catalog " + path("cat");

  // From the catalog, the same pixels as from the files with the same scale.
  const Result by_ref = toile("map --photo photo:model --fabric fabric:silky" + region + cat +
                              " -o " + path("ref.png") + " --save-doc " + path("look.xml"));
  ASSERT_EQ(by_ref.code, 0) << by_ref.output;
  ASSERT_EQ(toile("map --photo " + path("photo.png") + " --fabric " + path("swatch.png") +
                  " --fabric-ppcm 25" + region + " -o " + path("file.png"))
                .code,
            0);
  EXPECT_EQ(read_file(path("ref.png")), read_file(path("file.png")));
  // The saved document keeps the references, and the catalog links them.
  const std::string doc = read_file(path("look.xml"));
  EXPECT_TRUE(has(doc, "\"photo:model\"") && has(doc, "\"fabric:silky\"")) << doc;
  const nlohmann::json look = catalog_json("add-document " + path("look.xml"))["item"];
  EXPECT_EQ(look["document"]["inputs"].size(), 2u);
  ASSERT_EQ(toile("map document:look -o " + path("doc.png") + cat).code, 0);
  EXPECT_EQ(read_file(path("doc.png")), read_file(path("ref.png")));
  // A built-in procedural fabric, and refusals that name the reference.
  EXPECT_EQ(toile("map --photo photo:model --fabric fabric:plaid" + region + cat + " -o " +
                  path("plaid.png"))
                .code,
            0);
  const Result preset = toile("map --photo photo:model --fabric fabric:denim" + region + cat +
                              " -o " + path("x.png"));
  EXPECT_EQ(preset.code, 1);
  EXPECT_TRUE(has(preset.output, "fabric:denim: has no image")) << preset.output;
  const Result wrong = toile("map --photo fabric:silky --fabric fabric:silky" + region + cat +
                             " -o " + path("x.png"));
  EXPECT_EQ(wrong.code, 1);
  EXPECT_TRUE(has(wrong.output, "names a fabric, expected a photo")) << wrong.output;

  // toile drape: a style and a fabric's physical properties from the catalog.
  catalog("add-style " + std::string(TOILE_SOURCE_DIR) + "/data/garments/straight_skirt.json");
  const Result drape =
      toile("drape --pattern style:straight_skirt --fabric fabric:silky" + cat +
            " --stop-after arranged -q -o " + path("skirt.glb") + " --report " + path("r.json"));
  ASSERT_EQ(drape.code, 0) << drape.output;
  const nlohmann::json report = nlohmann::json::parse(read_file(path("r.json")));
  EXPECT_EQ(report["garment"], "straight_skirt");
  EXPECT_EQ(report["fabric"], "fabric:silky");
  const Result missing =
      toile("drape --pattern style:gown" + cat + " --stop-after arranged -q -o " + path("g.glb"));
  EXPECT_EQ(missing.code, 1);
  EXPECT_TRUE(has(missing.output, "no style named 'gown'")) << missing.output;
  EXPECT_FALSE(fs::exists(dir_ / "g.glb"));
}

}  // namespace
}  // namespace toile
