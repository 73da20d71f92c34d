#pragma once
// Small helpers shared by the tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "toile/error.hpp"

// GCC says ASan is on with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TOILE_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) && !defined(TOILE_TEST_UNDER_ASAN)
#define TOILE_TEST_UNDER_ASAN 1
#endif

/// Skips a test in the sanitizer build: for whole drapes and end-to-end
/// runs of the CLI that take minutes there (ASan's instrumentation makes the
/// solver 10-20 times slower) and that the dev build runs in full. The
/// sanitizer pass keeps every test of the parts they are made of.
#ifdef TOILE_TEST_UNDER_ASAN
#define TOILE_SKIP_UNDER_SANITIZERS(why) GTEST_SKIP() << "sanitizer build: " << (why)
#else
#define TOILE_SKIP_UNDER_SANITIZERS(why) static_cast<void>(why)
#endif

namespace toile::test {

/// The message of the `Error` (InputError unless named) that `f` throws, or
/// "" when it throws none; another exception passes through.
template <class Error = InputError, class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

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

/// What a shell command did: its exit code (−1 when it did not exit) and
/// its output.
struct CommandResult {
  int code;
  std::string output;
};

/// Runs `command` through the shell and collects its standard output (add
/// "2>&1" for its errors too).
inline CommandResult run_command(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The third-party data folder (../shared/data), or empty when absent.
inline std::filesystem::path shared_data() {
  const std::filesystem::path p = TOILE_SHARED_DATA;
  return std::filesystem::exists(p) ? p : std::filesystem::path();
}

}  // namespace toile::test
