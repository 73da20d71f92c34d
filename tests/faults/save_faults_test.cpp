// Saves under faults (issue 8): a process killed (SIGKILL) at a random
// moment while saving, many times over, leaves the old file intact or the
// new one complete, never a torn file; a disk that fills up during a save
// (simulated by RLIMIT_FSIZE, which fails writes past it as a full disk
// does) gives OutputError and leaves the previous file in place. Every save
// of the program goes through write_file_atomically (file_io.hpp); each kind
// of document is tried through its own save function.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <thread>

#include "faults/save_kinds.hpp"
#include "test_util.hpp"
#include "toile/error.hpp"

namespace toile {
namespace {

namespace fs = std::filesystem;
using test::save_kinds;
using test::SaveKind;
using test::slurp;

// What each version looks like on disk, saved once without faults.
std::array<std::string, 2> reference_bytes(const SaveKind& kind, const fs::path& dir) {
  std::array<std::string, 2> bytes;
  for (int v = 0; v < 2; ++v) {
    const fs::path p = dir / ("reference-" + std::to_string(v) + "-" + kind.file);
    kind.save(v, p);
    bytes[static_cast<std::size_t>(v)] = slurp(p);
  }
  return bytes;
}

TEST(SaveFaults, KilledMidSaveLeavesTheOldFileOrTheNewOneNeverATornOne) {
  constexpr int kTrials = 60;  // per kind
  std::mt19937 random(2026);
  for (const SaveKind& kind : save_kinds()) {
    SCOPED_TRACE(kind.name);
    const test::TempDir dir;
    const auto versions = reference_bytes(kind, dir.path());
    ASSERT_NE(versions[0], versions[1]);
    const fs::path target = dir / kind.file;
    kind.save(0, target);
    int torn = 0, killed_mid_run = 0;
    for (int trial = 0; trial < kTrials; ++trial) {
      const pid_t child = fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        for (int v = 1;; v = 1 - v) kind.save(v, target);  // saves until killed
      }
      std::this_thread::sleep_for(std::chrono::microseconds(random() % 20000));
      kill(child, SIGKILL);
      int status = 0;
      waitpid(child, &status, 0);
      if (WIFSIGNALED(status)) ++killed_mid_run;
      const std::string now = slurp(target);
      if (now != versions[0] && now != versions[1]) ++torn;
    }
    EXPECT_EQ(torn, 0) << "of " << kTrials << " kills";
    EXPECT_EQ(killed_mid_run, kTrials);
    // A kill may leave a hidden temporary file (".name.tmp-…") beside the
    // target, never the target half-written; the next save into the folder
    // removes those of dead processes, so at most the last kill's is left.
    int leftovers = 0;
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (f.path().filename().string().rfind("." + std::string(kind.file) + ".tmp-", 0) == 0)
        ++leftovers;
    EXPECT_LE(leftovers, 1);
  }
}

TEST(SaveFaults, AFullDiskGivesAnErrorAndKeepsThePreviousFile) {
  for (const SaveKind& kind : save_kinds()) {
    SCOPED_TRACE(kind.name);
    const test::TempDir dir;
    const auto versions = reference_bytes(kind, dir.path());
    const fs::path target = dir / kind.file;
    kind.save(0, target);
    // In a child: files may grow to half of the new version only.
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
      const rlim_t limit = versions[1].size() / 2;
      const rlimit r{limit, limit};
      setrlimit(RLIMIT_FSIZE, &r);
      try {
        kind.save(1, target);
        _exit(1);  // saved although the disk was full
      } catch (const OutputError& e) {
        _exit(std::string(e.what()).find(target.string()) != std::string::npos ? 0 : 2);
      } catch (...) {
        _exit(3);
      }
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: saved anyway, 2: message without the file, 3: other";
    EXPECT_EQ(slurp(target), versions[0]);
  }
}

// A target that cannot be written (its folder is a file; permissions would
// not stop root, as CI runs): OutputError naming it, nothing left behind.
TEST(SaveFaults, AnUnwritableTargetGivesAnErrorNamingIt) {
  for (const SaveKind& kind : save_kinds()) {
    SCOPED_TRACE(kind.name);
    const test::TempDir dir;
    std::ofstream(dir / "not-a-folder") << "a file";
    const fs::path target = dir / "not-a-folder" / kind.file;
    try {
      kind.save(0, target);
      ADD_FAILURE() << "saved into a file";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(dir / "not-a-folder"), "a file");
  }
}

}  // namespace
}  // namespace toile
