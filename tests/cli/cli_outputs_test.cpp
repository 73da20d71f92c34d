// Where the commands write (issue 23): every output of `toile map`,
// `toile drape`, `toile pattern convert` and `toile catalog export` into a
// regular file, a link, a FIFO, a character device of our own and a
// directory; and outputs on standard output ("-").

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "save_targets.hpp"
#include "test_util.hpp"
#include "toile/image/image_io.hpp"
#include "toile/pattern/pattern_json.hpp"
#include "toile/pattern/sample_garments.hpp"

namespace fs = std::filesystem;

namespace toile {
namespace {

// "" when `toile ARGS` exits with 0, else its exit code and output.
std::string toile_error(const std::string& args) {
  const test::CommandResult r = test::run_command(std::string(TOILE_CLI) + " " + args + " 2>&1");
  return r.code == 0 ? "" : "exit " + std::to_string(r.code) + ": " + r.output;
}

bool parses_as_json_with(const std::string& bytes, const char* key) {
  const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
  return !j.is_discarded() && j.contains(key);
}

// A small photo, and a fabric that maps onto it.
class CliOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    cv::Mat photo(60, 80, CV_8UC3, cv::Scalar(90, 140, 200));
    save_image(photo_, photo);
    map_args_ = "map --photo " + photo_.string() +
                " --fabric procedural:stripes --region '10,10 70,10 70,50 10,50' --mesh 3x3";
    ASSERT_EQ(toile_error(map_args_ + " -o " + (inputs_ / "reference.png").string()), "");
    reference_ = load_image(inputs_ / "reference.png");
    Pattern pattern;
    pattern.garments = {make_sample_garment("straight_skirt")};
    save_pattern_json(pattern, pattern_);
  }

  bool same_image(const std::string& bytes) const {
    if (bytes.empty()) return false;
    try {
      const cv::Mat got = decode_image(
          {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}, "output");
      return got.size() == reference_.size() && cv::norm(got, reference_, cv::NORM_INF) == 0;
    } catch (const std::exception&) {
      return false;
    }
  }

  test::TempDir inputs_;
  fs::path photo_ = inputs_ / "photo.png";
  fs::path pattern_ = inputs_ / "skirt.json";
  std::string map_args_;
  cv::Mat reference_;
};

TEST_F(CliOutputs, EveryCommandsOutputsTreatEveryTargetAsItIs) {
  TOILE_SKIP_UNDER_SANITIZERS("every command, drapes included, on five targets");
  const test::SaveWriter writers[] = {
      {"map -o", ".png",
       [&](const fs::path& p) { return toile_error(map_args_ + " -o " + p.string()); },
       [&](const std::string& b) { return same_image(b); }},
      {"map --report", ".json",
       [&](const fs::path& p) {
         return toile_error(map_args_ + " -o " + (inputs_ / "o.png").string() + " --report " +
                            p.string());
       },
       [](const std::string& b) { return parses_as_json_with(b, "mapped_pixels"); }},
      {"map --save-doc", ".xml",
       [&](const fs::path& p) {
         return toile_error(map_args_ + " -o " + (inputs_ / "o.png").string() + " --save-doc " +
                            p.string());
       },
       [](const std::string& b) { return b.find("</toile-mapping>") != std::string::npos; }},
      {"drape --report", ".json",
       [&](const fs::path& p) {
         return toile_error("drape --garment straight_skirt --grid 4 --stop-after arranged -q -o " +
                            (inputs_ / "d.glb").string() + " --report " + p.string());
       },
       [](const std::string& b) { return parses_as_json_with(b, "particles"); }},
      {"pattern convert", ".json",
       [&](const fs::path& p) {
         return toile_error("pattern convert " + pattern_.string() + " " + p.string() +
                            " --format json");
       },
       [&](const std::string& b) { return b == test::slurp_file(pattern_); }},
  };
  for (const test::SaveWriter& w : writers) test::expect_every_target_handled(w);
}

TEST_F(CliOutputs, CatalogExportTreatsEveryTargetAsItIs) {
  const std::string cat = " --catalog " + (inputs_ / "cat").string();
  // The export's metadata file is NAME.catalog.json: each target gets an
  // item of its own name (a swatch of its own colour: the catalog keeps one
  // item per image).
  int swatches = 0;
  const test::SaveWriter writer{
      "catalog export", ".catalog.json",
      [&](const fs::path& p) {
        const std::string name = p.filename().string().substr(
            0, p.filename().string().size() - std::string(".catalog.json").size());
        const fs::path swatch = inputs_ / (name + ".png");
        save_image(swatch, cv::Mat(8, 8, CV_8UC3, cv::Scalar(10 * ++swatches, 0, 0)));
        if (const std::string e =
                toile_error("catalog add-fabric " + swatch.string() + " --name " + name + cat);
            !e.empty()) {
          return e;
        }
        return toile_error("catalog export " + name + " " + p.parent_path().string() + cat);
      },
      [](const std::string& b) { return parses_as_json_with(b, "kind"); }};
  test::expect_every_target_handled(writer);
}

TEST_F(CliOutputs, DashWritesToStandardOutputAndMessagesGoToStderr) {
  const test::TempDir dir;
  // PNG by default; --format names another.
  const fs::path png = dir / "piped.png", report = dir / "report.json";
  ASSERT_EQ(test::run_command(std::string(TOILE_CLI) + " " + map_args_ + " -o - --report " +
                              report.string() + " > " + png.string())
                .code,
            0);
  EXPECT_TRUE(same_image(test::slurp_file(png)));
  const fs::path jpg = dir / "piped.jpg";
  ASSERT_EQ(test::run_command(std::string(TOILE_CLI) + " " + map_args_ + " -o - --format jpg > " +
                              jpg.string())
                .code,
            0);
  EXPECT_EQ(test::slurp_file(jpg).substr(0, 3), "\xFF\xD8\xFF");

  // The drape report on standard output is all that goes there.
  const test::CommandResult drape = test::run_command(
      std::string(TOILE_CLI) +
      " drape --garment straight_skirt --grid 4 --stop-after arranged -o " +
      (dir / "d.glb").string() + " --report - 2>" + (dir / "messages.txt").string());
  ASSERT_EQ(drape.code, 0);
  EXPECT_TRUE(parses_as_json_with(drape.output, "particles")) << drape.output;
  EXPECT_NE(test::slurp_file(dir / "messages.txt").find("wrote " + (dir / "d.glb").string()),
            std::string::npos);

  // The pattern, piped on to another command.
  const test::CommandResult piped =
      test::run_command(std::string(TOILE_CLI) + " pattern convert " + pattern_.string() +
                        " - --format json 2>/dev/null | wc -c");
  EXPECT_EQ(std::stoul(piped.output), fs::file_size(pattern_));
}

TEST_F(CliOutputs, TwoOutputsOnStandardOutputAreAUsageError) {
  const test::CommandResult map =
      test::run_command(std::string(TOILE_CLI) + " " + map_args_ + " -o - --report - 2>&1");
  EXPECT_EQ(map.code, 2);
  EXPECT_NE(map.output.find("-o and --report both go to standard output"), std::string::npos)
      << map.output;
  const test::CommandResult drape =
      test::run_command(std::string(TOILE_CLI) + " drape -o - --obj - 2>&1");
  EXPECT_EQ(drape.code, 2);
  const test::CommandResult folder =
      test::run_command(std::string(TOILE_CLI) + " drape --renders - 2>&1");
  EXPECT_EQ(folder.code, 2);
  EXPECT_NE(folder.output.find("--renders names a folder"), std::string::npos) << folder.output;
  const test::CommandResult no_format = test::run_command(
      std::string(TOILE_CLI) + " pattern convert " + pattern_.string() + " - 2>&1");
  EXPECT_EQ(no_format.code, 2);
  EXPECT_NE(no_format.output.find("--format"), std::string::npos) << no_format.output;
}

}  // namespace
}  // namespace toile
