// Replays every input kept in tests/fuzz/regressions/<entry>/ through its
// reader's fuzz entry: each once crashed, hung or leaked a reader (or is a
// hand-made hostile case), and must now be refused cleanly or read. Runs in
// every test build, sanitizers included.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"

namespace toile::fuzz {
namespace {

const std::filesystem::path kRegressions =
    std::filesystem::path(TOILE_SOURCE_DIR) / "tests" / "fuzz" / "regressions";

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, EveryKeptInputIsHandled) {
  int replayed = 0;
  for (const Entry& entry : entries()) {
    const std::filesystem::path dir = kRegressions / entry.name;
    ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir << " is missing";
    for (const auto& file : std::filesystem::directory_iterator(dir)) {
      if (file.path().filename() == "README.md") continue;
      SCOPED_TRACE(file.path().string());
      const std::vector<std::uint8_t> data = bytes_of(file.path());
      std::string refusal;
      EXPECT_NO_THROW(refusal = entry.run(data));
      // A file reader's refusal names the file (the entries call it fuzz.*).
      if (!refusal.empty() && entry.name != "cli_args") {
        EXPECT_NE(refusal.find("fuzz."), std::string::npos) << refusal;
      }
      ++replayed;
    }
  }
  EXPECT_GE(replayed, static_cast<int>(entries().size()));  // at least one input per reader
}

}  // namespace
}  // namespace toile::fuzz
