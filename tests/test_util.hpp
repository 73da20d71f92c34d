#pragma once
// Small helpers shared by the tests.

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace toile::test {

/// A fresh directory under the system's temporary folder, removed on exit.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("toile-test-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// The third-party data folder (../shared/data), or empty when absent.
inline std::filesystem::path shared_data() {
  const std::filesystem::path p = TOILE_SHARED_DATA;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

}  // namespace toile::test
