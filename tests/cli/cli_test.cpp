// The `toile` command, run as a user would: exit codes, messages, outputs.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_util.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace toile {
namespace {

using Outcome = test::CommandResult;  // output: stdout and stderr

Outcome run(const std::string& args) {
  return test::run_command(std::string(TOILE_CLI) + " " + args + " 2>&1");
}

TEST(Cli, HelpWorksAndBadArgumentsExitWithTwo) {
  EXPECT_EQ(run("--help").code, 0);
  const Outcome help = run("map --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("--shading"), std::string::npos);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("map").code, 2);  // -o is required
  EXPECT_EQ(run("map -o x.png").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  const Outcome bad_region =
      run("map --photo p.png --fabric procedural:plaid --region '1,2 3' -o x.png");
  EXPECT_EQ(bad_region.code, 2);
  EXPECT_NE(bad_region.output.find("--region"), std::string::npos);
}

TEST(Cli, BadInputFilesExitWithOneAndNameTheFile) {
  const test::TempDir dir;
  const Outcome missing =
      run("map " + (dir.path() / "none.xml").string() + " -o " + (dir.path() / "o.png").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.output.find("none.xml"), std::string::npos);
  std::ofstream(dir.path() / "junk.jpg") << "not an image";
  const Outcome junk = run("map --photo " + (dir.path() / "junk.jpg").string() +
                           " --fabric procedural:dots --region '0,0 10,0 10,10' -o " +
                           (dir.path() / "o.png").string());
  EXPECT_EQ(junk.code, 1);
  EXPECT_NE(junk.output.find("junk.jpg"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o.png"));
}

TEST(Cli, AbsurdInputsAreRefusedWithAMessageNotACrash) {
  const test::TempDir dir;
  save_image(dir.path() / "photo.png", make_sample_scene().photo);
  const std::string photo = (dir.path() / "photo.png").string();
  const std::string out = " -o " + (dir.path() / "o.png").string();
  struct Case {
    std::string args;
    int code;
    std::string message;
  } cases[] = {
      {"map " + dir.path().string() + out, 1, "not a regular file"},
      {"map --photo " + dir.path().string() + " --fabric color:#ff0000 --region '1,1 9,1 9,9'" +
           out,
       1, "not a regular file"},
      {"map --photo " + photo + " --fabric color:#ff0000 --region '1,1 9,1 9,9' -o x.gif", 2,
       "unknown image format"},
      {"map --photo " + photo + " --fabric color:#ff0000 --region '0,0 3e9,0 3e9,50'" + out, 1,
       "within ±1e6"},
      {"map --photo " + photo + " --fabric color:#ff0000 --region '0,0 1e9,1e-30 100,50'" + out, 1,
       "within ±1e6"},
      {"map --photo " + photo + " --fabric color:#ff0000 --region '5,5 5,5 5,5'" + out, 1,
       "encloses no area"},
      {"map --photo " + photo + " --fabric color:#ff0000 --region '1,1 9,1 9,9' --rotation nan" +
           out,
       2, "rotation"},
      {"map --photo " + photo + " --fabric procedural:dots:period=1000 --region '1,1 9,1 9,9'" +
           out,
       1, "texels"},
  };
  for (const Case& c : cases) {
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.rfind("toile: ", 0), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "o.png"));
}

TEST(Cli, MapsOneRegionWritesTheReportAndTheDocumentItUsed) {
  const test::TempDir dir;
  const SampleScene scene = make_sample_scene();
  save_image(dir.path() / "photo.png", scene.photo);
  const std::string out = (dir.path() / "out.png").string();
  const Outcome r = run("map --photo " + (dir.path() / "photo.png").string() +
                        " --fabric procedural:twill --region '250,450 520,450 540,790 230,790'"
                        " --mesh 3x5 --shading luminosity --gloss 0.2 -o " +
                        out + " --report " + (dir.path() / "r.json").string() + " --save-doc " +
                        (dir.path() / "doc.xml").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const cv::Mat result = load_image(out);
  EXPECT_EQ(result.size(), scene.photo.size());
  const auto report = nlohmann::json::parse(std::ifstream(dir.path() / "r.json"));
  EXPECT_EQ(report["width"], 768);
  EXPECT_EQ(report["height"], 1024);
  EXPECT_EQ(report["regions"], 1);
  EXPECT_GT(report["seconds"].get<double>(), 0.0);
  const MappingDocument doc = load_mapping_document(dir.path() / "doc.xml");
  EXPECT_EQ(doc.photo_href, "photo.png");
  ASSERT_EQ(doc.regions.size(), 1u);
  EXPECT_EQ(doc.regions[0].source_mesh.rows, 3);
  EXPECT_EQ(doc.regions[0].shading.mode, ShadingMode::kLuminosity);
  // The saved document renders the same image.
  const Outcome again = run("map " + (dir.path() / "doc.xml").string() + " -o " +
                            (dir.path() / "again.png").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(cv::norm(load_image(dir.path() / "again.png"), result, cv::NORM_INF), 0.0);
}

TEST(Cli, PixelsPerRepeatSetsTheScaleFromTheFabricsRepeat) {
  const test::TempDir dir;
  save_image(dir.path() / "photo.png", make_sample_scene().photo);
  // stripes:period=2 is a 2 cm repeat: 50 px per repeat is 25 px per cm.
  const Outcome r =
      run("map --photo " + (dir.path() / "photo.png").string() +
          " --fabric procedural:stripes:period=2 --region '300,500 460,500 460,700'"
          " --px-per-repeat 50 -o " +
          (dir.path() / "o.png").string() + " --save-doc " + (dir.path() / "d.xml").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_DOUBLE_EQ(load_mapping_document(dir.path() / "d.xml").regions[0].placement.px_per_cm,
                   25.0);
  EXPECT_EQ(run("map --photo p.png --fabric color:#ff0000 --region '1,1 5,1 5,5' "
                "--px-per-repeat 5 --px-per-cm 3 -o x.png")
                .code,
            2);
}

TEST(Cli, PatternInfoConvertAndSamples) {
  const test::TempDir dir;
  const Outcome samples = run("pattern samples -o " + dir.path().string());
  ASSERT_EQ(samples.code, 0) << samples.output;
  const std::string dress = (dir.path() / "sleeveless_dress.json").string();
  const Outcome info = run("pattern info " + dress + " --json --grid-cm 2");
  ASSERT_EQ(info.code, 0) << info.output;
  const auto j = nlohmann::json::parse(info.output);
  EXPECT_EQ(j["garments"], 1);
  ASSERT_EQ(j["pieces"].size(), 2u);
  EXPECT_EQ(j["pieces"][0]["name"], "front");
  EXPECT_GT(j["pieces"][0]["area_cm2"].get<double>(), 3000.0);
  // The sides in two at the waist's notch; above it the front's bust length
  // is eased into the back: a gathered seam, listed with its ratio.
  EXPECT_EQ(j["seams"], 6);
  bool eased = false;
  for (const auto& seam : j["seam_list"]) {
    if (seam["name"] != "front.right_side_top-back.left_side_top") continue;
    eased = seam["gathered"].get<bool>();
    EXPECT_NEAR(seam["gather_ratio"].get<double>(),
                seam["length_a_cm"].get<double>() / seam["length_b_cm"].get<double>(), 1e-9);
  }
  EXPECT_TRUE(eased) << j["seam_list"].dump();
  std::size_t particles = 0;
  for (const auto& p : j["pieces"]) particles += p["particles"].get<std::size_t>();
  EXPECT_EQ(j["particles"].get<std::size_t>(), particles);
  EXPECT_GT(j["springs"].get<std::size_t>(), 3 * particles);
  // .json → .cloth → .json keeps the garment's pieces and seams.
  const std::string cloth = (dir.path() / "d.cloth").string();
  ASSERT_EQ(run("pattern convert " + dress + " " + cloth).code, 0);
  const Outcome again = run("pattern info " + cloth + " --json");
  ASSERT_EQ(again.code, 0) << again.output;
  const auto k = nlohmann::json::parse(again.output);
  EXPECT_EQ(k["particles"], j["particles"]);
  EXPECT_EQ(k["seams"], 6);
  ASSERT_EQ(run("pattern convert " + cloth + " " + (dir.path() / "d.json").string()).code, 0);
  // Bad files: exit 1 with the file named.
  std::ofstream(dir.path() / "bad.cloth") << "1\n10 10\n1\np 3 2\n1\n0 0 9\n";
  const Outcome bad = run("pattern info " + (dir.path() / "bad.cloth").string());
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.output.find("bad.cloth:6:"), std::string::npos) << bad.output;
  EXPECT_EQ(run("pattern info " + (dir.path() / "x.obj").string()).code, 2);
}

TEST(Cli, PatternToDxfAndSewnBackAutomatically) {
  const test::TempDir dir;
  ASSERT_EQ(run("pattern samples -o " + dir.path().string()).code, 0);
  const std::string dress = (dir.path() / "sleeveless_dress.json").string();
  const std::string dxf = (dir.path() / "dress.dxf").string();
  // To DXF-AAMA: the seams are what it cannot hold, and it says so.
  const Outcome to_dxf = run("pattern convert " + dress + " " + dxf + " 2>&1");
  ASSERT_EQ(to_dxf.code, 0) << to_dxf.output;
  EXPECT_NE(to_dxf.output.find("left out: 6 seam(s)"), std::string::npos) << to_dxf.output;
  const auto dxf_info = nlohmann::json::parse(run("pattern info " + dxf + " --json").output);
  EXPECT_EQ(dxf_info["seams"], 0);
  // Sewn again from the pieces alone: the dress's six seams.
  const std::string sewn = (dir.path() / "sewn.json").string();
  const Outcome sew = run("pattern sew " + dxf + " " + sewn);
  ASSERT_EQ(sew.code, 0) << sew.output;
  EXPECT_NE(sew.output.find("6 seam(s) sewn"), std::string::npos) << sew.output;
  EXPECT_EQ(nlohmann::json::parse(run("pattern info " + sewn + " --json").output)["seams"], 6);
  EXPECT_EQ(run("pattern sew " + dxf + " " + sewn + " --min-confidence 2").code, 2);
}

TEST(Cli, DemoWritesThePhotoTheDocumentAndMappedImages) {
  TOILE_SKIP_UNDER_SANITIZERS("the whole demo");
  const test::TempDir dir;
  const Outcome r = run("demo -o " + dir.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "sample.xml"));
  for (const char* name : {"plaid", "stripes", "twill", "dots"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / ("mapped-" + std::string(name) + ".png")));
  }
  const Outcome doc =
      run("map " + (dir.path() / "sample.xml").string() + " -o " + (dir.path() / "x.png").string());
  EXPECT_EQ(doc.code, 0) << doc.output;
  // And the dress draped on the avatar.
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "drape.glb"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "drape" / "three_quarter.png"));
  const auto report = nlohmann::json::parse(std::ifstream(dir.path() / "drape-report.json"));
  EXPECT_TRUE(report["sewn"].get<bool>());
  EXPECT_EQ(report["penetrating_particles"].get<int>(), 0);
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A coarse skirt on the avatar, every output asked for.
TEST(Cli, DrapeWritesGltfObjRendersAndTheReport) {
  TOILE_SKIP_UNDER_SANITIZERS("a whole drape through the CLI");
  const test::TempDir dir;
  const auto d = [&](const char* name) { return (dir.path() / name).string(); };
  const Outcome r = run("drape --garment straight_skirt --grid 4 -q -o " + d("out.glb") +
                        " --obj " + d("out.obj") + " --renders " + d("views") + " --fit-map " +
                        d("fit") + " --render-size 64 --report " + d("report.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string glb = slurp(dir.path() / "out.glb");
  ASSERT_GT(glb.size(), 20u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_NE(glb.find("\"body\""), std::string::npos);
  EXPECT_NE(glb.find("\"garment\""), std::string::npos);
  const std::string obj = slurp(dir.path() / "out.obj");
  EXPECT_NE(obj.find("o body\n"), std::string::npos);
  EXPECT_NE(obj.find("o garment\n"), std::string::npos);
  for (const char* view : {"front", "back", "left", "right", "three_quarter"}) {
    const cv::Mat image = load_image(dir.path() / "views" / (std::string(view) + ".png"));
    EXPECT_EQ(image.cols, 64);
    EXPECT_EQ(image.rows, 64);
    // The fit map: the same view with the legend's ramp along the bottom,
    // blue (compressed) at its left end and red (stretched) at its right.
    const cv::Mat fit = load_image(dir.path() / "fit" / (std::string(view) + ".png"));
    ASSERT_EQ(fit.size(), image.size());
    const cv::Vec3b blue = fit.at<cv::Vec3b>(44, 17), red = fit.at<cv::Vec3b>(44, 46);
    EXPECT_GT(blue[0], blue[2] + 60) << view;  // BGR
    EXPECT_GT(red[2], red[0] + 60) << view;
  }
  const auto report = nlohmann::json::parse(slurp(dir.path() / "report.json"));
  for (const char* key :
       {"particles", "springs", "body_triangles", "seconds_total", "seconds_sewing",
        "seconds_settle", "steps", "seam_gap_max_mm", "penetrating_particles", "penetration_max_mm",
        "strain_max", "strain_p99", "collision_tests"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_TRUE(report["sewn"].get<bool>());
  EXPECT_LT(report["seam_gap_max_mm"].get<double>(), 1.0);
  EXPECT_GT(report["collision_tests"].get<long long>(), 0);
}

TEST(Cli, DrapeRefusesBadBodiesAndPatternsAndWritesNothing) {
  TOILE_SKIP_UNDER_SANITIZERS("whole drapes through the CLI");
  const test::TempDir dir;
  const std::string out = (dir.path() / "out.glb").string();
  std::ofstream(dir.path() / "junk.obj") << "v 1 2\nthis is not a mesh\n";
  const Outcome junk = run("drape --body " + (dir.path() / "junk.obj").string() + " -o " + out);
  EXPECT_EQ(junk.code, 1) << junk.output;
  EXPECT_NE(junk.output.find("junk.obj"), std::string::npos) << junk.output;
  EXPECT_FALSE(std::filesystem::exists(out));

  // A skirt whose first seam sews the front's side (60 cm) to a 3 cm patch:
  // a gather of 20:1, which no garment has.
  auto pattern = nlohmann::json::parse(
      slurp(std::string(TOILE_SOURCE_DIR) + "/data/garments/straight_skirt.json"));
  nlohmann::json patch = pattern["garments"][0]["pieces"][0];
  patch["name"] = "patch";
  patch["outline"] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  patch["edges"] = {{{"name", "e0"}, {"from", 0}, {"to", 1}}};
  pattern["garments"][0]["pieces"].push_back(patch);
  pattern["garments"][0]["seams"][0]["b"] = {{"piece", "patch"}, {"from", 0}, {"to", 1}};
  std::ofstream(dir.path() / "bad.json") << pattern.dump();
  const Outcome bad = run("drape --pattern " + (dir.path() / "bad.json").string() + " -o " + out);
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("front.right_side-back.left_side"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("more than any garment gathers"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run("drape --avatar women-99 -o " + out).code, 1);
  EXPECT_EQ(run("drape --body a.obj --avatar women-38").code, 2);
  // Layers: not with --pattern; FILE[:GARMENT][@FABRIC]; LAYER.PIECE=FABRIC.
  EXPECT_EQ(run("drape --layer sample:tshirt --garment tshirt -o " + out).code, 2);
  EXPECT_EQ(run("drape --layer sample:tshirt@ -o " + out).code, 2);
  const Outcome bare_piece = run(
      "drape --layer sample:tshirt --layer sample:straight_skirt --piece-fabric front=denim -o " +
      out);
  EXPECT_EQ(bare_piece.code, 2);
  EXPECT_NE(bare_piece.output.find("LAYER.PIECE=FABRIC"), std::string::npos) << bare_piece.output;
  const Outcome no_layer =
      run("drape --layer sample:tshirt --piece-fabric 2.front=denim -o " + out);
  EXPECT_EQ(no_layer.code, 2);
  EXPECT_NE(no_layer.output.find("no layer '2'"), std::string::npos) << no_layer.output;
  EXPECT_EQ(run("drape --layer sample:no_such_sample -o " + out).code, 1);
  // An output named for another format: a glTF written as a PNG opens in
  // nothing. Refused before any work, naming what to use instead.
  const std::string png = (dir.path() / "drape.png").string();
  const Outcome as_png = run("drape -o " + png);
  EXPECT_EQ(as_png.code, 2) << as_png.output;
  EXPECT_NE(as_png.output.find("--renders"), std::string::npos) << as_png.output;
  EXPECT_EQ(run("drape -o " + out + " --obj " + (dir.path() / "body.glb").string()).code, 2);
  EXPECT_FALSE(std::filesystem::exists(png));
  // A piece's own fabric: malformed, an unknown fabric, a piece the garment lacks.
  const Outcome no_piece = run("drape --piece-fabric =denim -o " + out);
  EXPECT_EQ(no_piece.code, 2) << no_piece.output;
  EXPECT_NE(no_piece.output.find("expected PIECE=FABRIC, got '=denim'"), std::string::npos)
      << no_piece.output;
  EXPECT_EQ(run("drape --piece-fabric front=tweed -o " + out).code, 1);
  const Outcome sleeve = run("drape --piece-fabric sleeve=denim -o " + out);
  EXPECT_EQ(sleeve.code, 1) << sleeve.output;
  EXPECT_NE(sleeve.output.find("no piece 'sleeve' to wear denim"), std::string::npos)
      << sleeve.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Two layers, the outer one sewn only (a whole layered drape takes half a
// minute here; docs/benchmarks.md): both in the outputs (garment_1 the
// innermost), a report per layer with its own fabric and piece fabrics,
// and a run verdict that is failed exactly when a layer's is, with the exit
// code to match.
TEST(Cli, DrapeLayersWritesEveryLayerAndAReportPerLayer) {
  TOILE_SKIP_UNDER_SANITIZERS("a two-layer drape through the CLI");
  const test::TempDir dir;
  const auto d = [&](const char* name) { return (dir.path() / name).string(); };
  const Outcome r =
      run("drape --layer sample:tshirt --layer sample:straight_skirt@denim --grid 4 "
          "--stop-after sewn --piece-fabric 2.back=wool_suiting "
          "--piece-fabric tshirt.front=silk_charmeuse -o " +
          d("out.glb") + " --obj " + d("out.obj") + " --report " + d("report.json"));
  ASSERT_TRUE(r.code == 0 || r.code == 3) << r.output;
  const auto report = nlohmann::json::parse(slurp(dir.path() / "report.json"));
  ASSERT_EQ(report["layers"].size(), 2u);
  const auto& inner = report["layers"][0];
  const auto& outer = report["layers"][1];
  EXPECT_EQ(inner["garment"], "tshirt");
  EXPECT_EQ(inner["piece_fabrics"]["front"], "silk_charmeuse");
  EXPECT_NE(inner["verdict"], "unchecked");  // the layers beneath are draped whatever --stop-after
  EXPECT_EQ(outer["garment"], "straight_skirt");
  EXPECT_EQ(outer["fabric"], "denim");
  EXPECT_EQ(outer["piece_fabrics"]["back"], "wool_suiting");
  EXPECT_EQ(outer["verdict"], "unchecked");
  const bool failed = inner["verdict"] == "failed";
  EXPECT_EQ(report["verdict"], failed ? "failed" : "unchecked");
  EXPECT_EQ(r.code, failed || !outer["sewn"].get<bool>() ? 3 : 0) << r.output;
  const std::string obj = slurp(dir.path() / "out.obj");
  for (const char* object : {"o body\n", "o garment_1\n", "o garment_2\n"}) {
    EXPECT_NE(obj.find(object), std::string::npos) << object;
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out.glb"));
}

// A skirt whose back is denim: the report names it, and it drapes.
TEST(Cli, DrapeDressesAPieceInItsOwnFabric) {
  TOILE_SKIP_UNDER_SANITIZERS("a whole drape through the CLI");
  const test::TempDir dir;
  const auto d = [&](const char* name) { return (dir.path() / name).string(); };
  const Outcome r = run("drape --garment straight_skirt --grid 4 -q --piece-fabric back=denim -o " +
                        d("out.glb") + " --report " + d("report.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto report = nlohmann::json::parse(slurp(dir.path() / "report.json"));
  EXPECT_EQ(report["piece_fabrics"]["back"], "denim");
  EXPECT_EQ(report["fabric"], "cotton_shirting");
  EXPECT_TRUE(report["sewn"].get<bool>());
  EXPECT_EQ(report["penetrating_particles"].get<int>(), 0);
}

}  // namespace
}  // namespace toile
