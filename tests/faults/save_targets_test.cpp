// What a save does to each kind of target (issue 23): every kind of file the
// core library saves, through its own save function, into a regular file, a
// symbolic link, a FIFO, a character device of our own and a directory; then
// what only write_file_atomically sees: dangling links, block devices,
// standard streams, new files' permissions and the temporary files of saves
// whose process died.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "faults/save_kinds.hpp"
#include "save_targets.hpp"
#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace toile {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& save) {
  return test::error_message<OutputError>(save);
}

TEST(SaveTargets, EveryKindOfFileTreatsEveryTargetAsItIs) {
  for (const test::SaveKind& kind : test::save_kinds()) {
    test::TempDir reference_dir;
    const fs::path reference = reference_dir / kind.file;
    kind.save(1, reference);
    const std::string expected = test::slurp(reference);
    const test::SaveWriter writer{
        kind.name, fs::path(kind.file).extension().string(),
        [&](const fs::path& p) { return error_of([&] { kind.save(1, p); }); },
        [&](const std::string& bytes) { return bytes == expected; }};
    test::expect_every_target_handled(writer);
  }
}

TEST(SaveTargets, ADanglingLinkIsRefusedAndLeftAsItIs) {
  const test::TempDir dir;
  const fs::path link = dir / "out.txt";
  fs::create_symlink(dir / "missing" / "target.txt", link);
  const std::string error = error_of([&] { write_file_atomically(link, "new"); });
  EXPECT_NE(error.find("dangling"), std::string::npos) << error;
  EXPECT_NE(error.find(link.string()), std::string::npos) << error;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(SaveTargets, ABlockDeviceIsRefusedWithoutBeingOpened) {
  const test::TempDir dir;
  const fs::path disk = dir / "disk";
  // A loop device's numbers; the node is ours, in a temporary folder.
  if (::mknod(disk.c_str(), S_IFBLK | 0600, ::makedev(7, 0)) != 0) {
    GTEST_SKIP() << "mknod needs root: " << std::strerror(errno);
  }
  const std::string error = error_of([&] { write_file_atomically(disk, "new"); });
  EXPECT_NE(error.find("block device"), std::string::npos) << error;
  struct stat st {};
  ASSERT_EQ(::lstat(disk.c_str(), &st), 0);
  EXPECT_TRUE(S_ISBLK(st.st_mode));
}

TEST(SaveTargets, StandardStreamPathsAreWrittenThroughTheirDescriptor) {
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  std::string received;
  std::thread reader([&] {
    char buf[256];
    ssize_t n;
    while ((n = ::read(ends[0], buf, sizeof buf)) > 0)
      received.append(buf, static_cast<std::size_t>(n));
  });
  write_file_atomically("/proc/self/fd/" + std::to_string(ends[1]), "one ");
  write_file_atomically("/dev/fd/" + std::to_string(ends[1]), "two");
  ::close(ends[1]);
  reader.join();
  ::close(ends[0]);
  EXPECT_EQ(received, "one two");
}

TEST(SaveTargets, AReaderThatLeavesGivesAnErrorNotADeadProcess) {
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  ::close(ends[0]);  // nobody reads: a write raises SIGPIPE, which must not kill us
  const std::string error = error_of([&] {
    write_file_atomically("/dev/fd/" + std::to_string(ends[1]), std::string(1 << 16, 'x'));
  });
  ::close(ends[1]);
  EXPECT_NE(error.find("Broken pipe"), std::string::npos) << error;
}

TEST(SaveTargets, ANewFileGetsTheUsualPermissionsLessTheUmask) {
  const test::TempDir dir;
  const mode_t old = ::umask(027);
  write_file_atomically(dir / "new.txt", "x");
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST(SaveTargets, TemporaryFilesOfADeadSaveAreRemovedByTheNextSaveOnly) {
  const test::TempDir dir;
  const fs::path target = dir / "big.bin";
  // A child saving a large file, killed while its temporary file exists.
  fs::path left;
  for (int attempt = 0; attempt < 20 && left.empty(); ++attempt) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      write_file_atomically(target, std::string(64 << 20, 'x'));
      _exit(0);
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (left.empty() && std::chrono::steady_clock::now() < until) {
      for (const auto& e : fs::directory_iterator(dir.path())) {
        if (is_save_temp_name(e.path().filename().string())) left = e.path();
      }
    }
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    if (!left.empty() && !fs::exists(left)) left.clear();  // it had finished
  }
  ASSERT_FALSE(left.empty()) << "no save was caught mid-write";
  // The same name with a live process's pid (ours) is somebody saving now.
  std::string name = left.filename().string();
  const std::size_t tail = name.rfind('-');
  const std::size_t pid_at = name.rfind('-', tail - 1) + 1;
  name.replace(pid_at, tail - pid_at, std::to_string(::getpid()));
  const fs::path live = dir / name;
  std::ofstream(live) << "in progress";

  write_file_atomically(dir / "other.txt", "a later save into the same folder");
  EXPECT_FALSE(fs::exists(left)) << "the dead save's temporary file is gone";
  EXPECT_TRUE(fs::exists(live)) << "a live process's temporary file is left";
}

}  // namespace
}  // namespace toile
