// The catalog under faults (issue 8): a process killed (SIGKILL) at a random
// moment while it adds photos and fabrics, many times over, leaves a
// catalog that `check` finds clean or that `check --repair` makes clean,
// and every add that had returned (committed) is still there with its file.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "catalog_test_util.hpp"
#include "test_util.hpp"

namespace toile::catalog {
namespace {

namespace fs = std::filesystem;
using test::opts;

// Reads what the child wrote to `fd` until it closes: one committed name a line.
std::vector<std::string> read_lines(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, buffer + n);
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos;
       start = end + 1)
    lines.push_back(text.substr(start, end - start));
  return lines;
}

// The `k`th add of a trial: an image of noise, so that no two images are the
// same bytes (an add of bytes already stored returns the item that has
// them), added as a photo (even `k`) or a fabric.
AddResult add_one(Catalog& catalog, const fs::path& images, int trial, int k) {
  const std::string name = "t" + std::to_string(trial) + "-" + std::to_string(k);
  cv::Mat noise(64, 96, CV_8UC3);
  cv::RNG(static_cast<std::uint64_t>(trial * 1000 + k + 1)).fill(noise, cv::RNG::UNIFORM, 0, 256);
  const fs::path file = images / (name + ".png");
  save_image(file, noise);
  return k % 2 == 0 ? catalog.add_photo(file, opts(name))
                    : catalog.add_fabric(file, opts(name), {});
}

// Adds photos and fabrics until killed, writing each name to `fd` once its
// add has returned. Never returns.
[[noreturn]] void add_until_killed(const fs::path& catalog_dir, const fs::path& images, int trial,
                                   int fd) {
  const auto catalog = open_catalog(catalog_dir);
  if (write(fd, "open\n", 5) != 5) _exit(2);
  for (int k = 0;; ++k) {
    const AddResult result = add_one(*catalog, images, trial, k);
    const std::string line = (k % 2 == 0 ? "p " : "f ") + result.item.name + "\n";
    if (write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) _exit(2);
  }
}

TEST(CatalogFaults, KilledAtRandomDuringAddsLosesNothingCommitted) {
  // The child must not wait on OpenCV worker threads that fork() did not copy.
  cv::setNumThreads(0);
  constexpr int kTrials = 40;
  const toile::test::TempDir dir;
  const fs::path catalog_dir = dir / "catalog";
  const fs::path images = dir / "images";
  fs::create_directories(images);
  // The catalog is created once, so each child goes straight to adding. The
  // kills land within the time of a few adds, timed here on this machine
  // (a fixed window is all before the first commit under ASan on a loaded
  // machine, and all after many on a fast one).
  const auto start = std::chrono::steady_clock::now();
  {
    const auto catalog = open_catalog(catalog_dir);
    for (int k = 0; k < 4; ++k) add_one(*catalog, images, kTrials, k);
  }
  const auto kill_window = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::steady_clock::now() - start);
  std::mt19937 random(8);
  int committed = 0, repaired = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(pipe_fds[0]);
      add_until_killed(catalog_dir, images, trial, pipe_fds[1]);
    }
    close(pipe_fds[1]);
    // Wait until the child has the catalog open, then kill it mid-adds.
    char ready[5];
    ASSERT_EQ(read(pipe_fds[0], ready, sizeof ready), 5);
    std::this_thread::sleep_for(std::chrono::microseconds(random() % kill_window.count()));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child stopped on its own";
    const std::vector<std::string> added = read_lines(pipe_fds[0]);
    close(pipe_fds[0]);

    const auto catalog = open_catalog(catalog_dir);
    const CheckReport before = catalog->check(false);
    if (!before.clean()) {
      ++repaired;
      EXPECT_TRUE(before.database_errors.empty()) << before.database_errors.front();
      EXPECT_TRUE(before.missing_files.empty()) << before.missing_files.front();
      EXPECT_TRUE(catalog->check(true).clean());
      EXPECT_TRUE(catalog->check(false).clean());
    }
    for (const std::string& line : added) {
      const Kind kind = line[0] == 'p' ? Kind::kPhoto : Kind::kFabric;
      const std::optional<Item> item = catalog->find(kind, line.substr(2));
      ASSERT_TRUE(item.has_value()) << line << " was committed and is gone";
      ASSERT_TRUE(item->file.has_value());
      EXPECT_TRUE(fs::exists(catalog->file_path(*item->file))) << line;
    }
    committed += static_cast<int>(added.size());
  }
  // The kills land both after adds had committed and in the middle of
  // adds, leaving work for the repair (a stored file whose row never came,
  // a temporary file).
  EXPECT_GT(committed, 0);
  EXPECT_GT(repaired, 0);
  std::printf(
      "%d kills within %lld ms, %d adds committed before them, %d catalogs needed --repair\n",
      kTrials, static_cast<long long>(kill_window.count() / 1000), committed, repaired);
}

}  // namespace
}  // namespace toile::catalog
