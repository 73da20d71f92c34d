// `fuzz_messages`: the bad-input corpus as a Markdown table, each kept
// regression input with what its reader says about it (for
// docs/reliability.md).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"

int main() {
  const std::filesystem::path root =
      std::filesystem::path(TOILE_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  std::printf("| reader | input | message |\n|---|---|---|\n");
  for (const toile::fuzz::Entry& entry : toile::fuzz::entries()) {
    std::vector<std::filesystem::path> files;
    for (const auto& f : std::filesystem::directory_iterator(root / entry.name)) {
      files.push_back(f.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      std::ifstream in(file, std::ios::binary);
      const std::vector<std::uint8_t> data{std::istreambuf_iterator<char>(in), {}};
      std::string message = entry.run(data);
      if (message.empty()) message = "(read: nothing wrong with it)";
      std::replace(message.begin(), message.end(), '\n', ' ');
      std::replace(message.begin(), message.end(), '|', '/');
      std::printf("| %s | `%s` | %s |\n", std::string(entry.name).c_str(), file.filename().c_str(),
                  message.c_str());
    }
  }
  return 0;
}
