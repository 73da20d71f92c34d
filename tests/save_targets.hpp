#pragma once
// One check for every writer of the program: what a save does to each kind
// of target (docs/reliability.md, "What a save does to its target"). A
// regular file keeps its permission bits, a symbolic link is kept and its
// target gets the content, a FIFO's reader gets the whole file, a character
// device is written and never replaced, a directory is refused.

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace toile::test {

/// A writer under test: `write` saves to a path and returns "" or the error
/// it gave (an exception's message, or a command's output with its exit
/// code); `complete` tells whether bytes read back are a whole output.
struct SaveWriter {
  std::string name;
  std::string extension;  ///< the target's extension (".png", ".json"…)
  std::function<std::string(const std::filesystem::path&)> write;
  std::function<bool(const std::string&)> complete;
};

inline std::string slurp_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The hidden temporary files a save leaves beside its target (none, once
/// it has returned).
inline int temp_files_in(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  }
  return n;
}

inline void expect_regular_file_keeps_its_mode(const SaveWriter& w, const TempDir& dir) {
  const std::filesystem::path target = dir / ("private" + w.extension);
  std::ofstream(target) << "old";
  ASSERT_EQ(::chmod(target.c_str(), 0600), 0);
  ASSERT_EQ(w.write(target), "");
  struct stat st {};
  ASSERT_EQ(::lstat(target.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
  EXPECT_EQ(st.st_mode & 07777, 0600u) << "a mode-600 file stays 600";
  EXPECT_TRUE(w.complete(slurp_file(target)));
  EXPECT_EQ(temp_files_in(dir.path()), 0);
}

inline void expect_link_kept_and_its_target_written(const SaveWriter& w, const TempDir& dir) {
  const std::filesystem::path real_dir = dir / "elsewhere";
  std::filesystem::create_directories(real_dir);
  const std::filesystem::path real = real_dir / ("real" + w.extension);
  std::ofstream(real) << "old";
  // Two links in a chain: out -> middle -> elsewhere/real.
  const std::filesystem::path middle = dir / ("middle" + w.extension);
  const std::filesystem::path link = dir / ("link" + w.extension);
  std::filesystem::create_symlink(real, middle);
  std::filesystem::create_symlink(middle.filename(), link);
  ASSERT_EQ(w.write(link), "");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(std::filesystem::read_symlink(link), middle.filename());
  EXPECT_TRUE(std::filesystem::is_symlink(middle));
  EXPECT_TRUE(w.complete(slurp_file(real))) << "the link's final target holds the new content";
  EXPECT_EQ(temp_files_in(dir.path()), 0);
  EXPECT_EQ(temp_files_in(real_dir), 0);
}

inline void expect_fifo_reader_gets_the_whole_file(const SaveWriter& w, const TempDir& dir) {
  const std::filesystem::path fifo = dir / ("pipe" + w.extension);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::string received;
  std::thread reader([&] { received = slurp_file(fifo); });
  const std::string error = w.write(fifo);
  if (!error.empty()) {
    // Unblock the reader, which waits for a writer.
    std::ofstream unblock(fifo);
  }
  reader.join();
  ASSERT_EQ(error, "");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO is still a FIFO";
  EXPECT_TRUE(w.complete(received)) << "the reader got " << received.size() << " bytes";
  EXPECT_EQ(temp_files_in(dir.path()), 0);
}

// A character device of our own, standing in for /dev/null: never the real
// one. Needs root (mknod) and a folder whose file system allows devices.
inline void expect_device_written_never_replaced(const SaveWriter& w, const TempDir& dir) {
  const std::filesystem::path device = dir / ("null" + w.extension);
  if (::mknod(device.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0) {
    std::printf("[ skipped  ] %s: a character device: mknod needs root (%s)\n", w.name.c_str(),
                std::strerror(errno));
    return;
  }
  std::FILE* probe = std::fopen(device.c_str(), "w");
  if (probe == nullptr) {
    std::printf("[ skipped  ] %s: a character device: %s does not allow devices (%s)\n",
                w.name.c_str(), dir.path().c_str(), std::strerror(errno));
    return;
  }
  std::fclose(probe);
  ASSERT_EQ(w.write(device), "");
  struct stat st {};
  ASSERT_EQ(::lstat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
  EXPECT_EQ(st.st_rdev, ::makedev(1, 3));
  EXPECT_EQ(temp_files_in(dir.path()), 0);
}

inline void expect_directory_refused(const SaveWriter& w, const TempDir& dir) {
  const std::filesystem::path folder = dir / ("folder" + w.extension);
  std::filesystem::create_directories(folder / "inside");
  const std::string error = w.write(folder);
  EXPECT_NE(error.find("directory"), std::string::npos) << "got: " << error;
  EXPECT_TRUE(std::filesystem::is_directory(folder / "inside"));
  EXPECT_EQ(temp_files_in(dir.path()), 0);
}

/// Every case above for one writer, each in a folder of its own.
inline void expect_every_target_handled(const SaveWriter& w) {
  SCOPED_TRACE(w.name);
  {
    const TempDir dir;
    expect_regular_file_keeps_its_mode(w, dir);
  }
  {
    const TempDir dir;
    expect_link_kept_and_its_target_written(w, dir);
  }
  {
    const TempDir dir;
    expect_fifo_reader_gets_the_whole_file(w, dir);
  }
  {
    const TempDir dir;
    expect_device_written_never_replaced(w, dir);
  }
  {
    const TempDir dir;
    expect_directory_refused(w, dir);
  }
}

}  // namespace toile::test
