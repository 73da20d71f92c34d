// The catalog under stress: a process killed in the middle of an add, two
// processes adding at once, files lost or left behind.

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "catalog/catalog_test_util.hpp"
#include "test_util.hpp"
#include "toile/catalog/catalog.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

using test::count_files;
using test::opts;
using test::write_image;

// Runs `body` in a child process; returns its wait status. The child never
// returns into the test framework: it exits with 0, or 1 after printing
// the exception.
template <class F>
pid_t spawn(F&& body) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  int code = 0;
  try {
    body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "child %d: %s\n", static_cast<int>(getpid()), e.what());
    code = 1;
  }
  std::fflush(nullptr);
  _exit(code);
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(CatalogStore, KilledBetweenFileAndRowLeavesAnOrphanThatRepairRemoves) {
  const toile::test::TempDir dir;
  const fs::path cat = dir / "cat";
  open_catalog(cat);  // created before, so that the child only adds
  const fs::path photo = write_image(dir / "model.png", 9, 400, 300);

  const pid_t child = spawn([&] {
    const auto catalog = open_catalog(cat);
    AddOptions options;
    options.after_file_written = [] { raise(SIGKILL); };
    catalog->add_photo(photo, options);
  });
  const int status = wait_for(child);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);

  // The file (and its thumbnail) reached the store; no row did.
  EXPECT_EQ(count_files(cat / "files"), 1);
  const auto catalog = open_catalog(cat);
  EXPECT_TRUE(catalog->list({.kind = Kind::kPhoto, .tag = ""}).empty());
  const CheckReport found = catalog->check(false);
  EXPECT_FALSE(found.clean());
  ASSERT_EQ(found.orphan_files.size(), 1u);
  EXPECT_EQ(found.orphan_files[0].extension(), ".png");
  EXPECT_EQ(found.orphan_thumbnails.size(), 1u);
  EXPECT_TRUE(found.missing_files.empty());
  EXPECT_TRUE(found.database_errors.empty());
  EXPECT_EQ(count_files(cat / "files"), 1);  // a check alone changes nothing

  const CheckReport repaired = catalog->check(true);
  EXPECT_TRUE(repaired.repaired);
  EXPECT_TRUE(repaired.clean());
  EXPECT_EQ(count_files(cat / "files"), 0);
  EXPECT_FALSE(fs::exists(found.orphan_thumbnails[0]));
  EXPECT_TRUE(catalog->check(false).clean());
  EXPECT_TRUE(catalog->check(false).orphan_files.empty());

  // The add can be made again, whole.
  const AddResult again = catalog->add_photo(photo, {});
  EXPECT_TRUE(again.added);
  EXPECT_TRUE(fs::exists(catalog->file_path(*again.item.file)));
  EXPECT_TRUE(catalog->check(false).clean());
}

TEST(CatalogStore, TwoProcessesAddingAtOnceLoseNothing) {
  const toile::test::TempDir dir;
  const fs::path cat = dir / "cat";
  const std::size_t built_in = open_catalog(cat)->list({}).size();
  constexpr int kPerWriter = 40;
  for (int w = 0; w < 2; ++w) {
    fs::create_directories(dir / std::to_string(w));
    for (int i = 0; i < kPerWriter; ++i) {
      // Seeds below 256: each image's bytes differ from every other's.
      write_image(dir / std::to_string(w) / (std::to_string(i) + ".png"), kPerWriter * w + i);
    }
  }
  // Both start on the same signal, so that their adds overlap.
  int go[2];
  ASSERT_EQ(pipe(go), 0);
  std::vector<pid_t> writers;
  for (int w = 0; w < 2; ++w) {
    writers.push_back(spawn([&, w] {
      close(go[1]);
      char byte = 0;
      if (read(go[0], &byte, 1) != 1) throw std::runtime_error("no start signal");
      const auto catalog = open_catalog(cat);
      for (int i = 0; i < kPerWriter; ++i) {
        const fs::path file = dir / std::to_string(w) / (std::to_string(i) + ".png");
        catalog->add_photo(file, opts("w" + std::to_string(w) + "-" + std::to_string(i), "",
                                      {"writer-" + std::to_string(w)}));
        // Readers in between, as a studio would.
        if (i % 10 == 0) catalog->search("writer", Kind::kPhoto);
      }
    }));
  }
  close(go[0]);
  ASSERT_EQ(write(go[1], "gg", 2), 2);
  close(go[1]);
  for (const pid_t pid : writers) {
    const int status = wait_for(pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
  }

  const auto catalog = open_catalog(cat);
  EXPECT_EQ(catalog->list({}).size(), built_in + 2 * kPerWriter);
  EXPECT_EQ(catalog->list({.kind = std::nullopt, .tag = "writer-0"}).size(),
            std::size_t{kPerWriter});
  EXPECT_EQ(catalog->list({.kind = std::nullopt, .tag = "writer-1"}).size(),
            std::size_t{kPerWriter});
  EXPECT_EQ(catalog->search("writer", std::nullopt).size(), std::size_t{2 * kPerWriter});
  EXPECT_EQ(count_files(cat / "files"), 2 * kPerWriter);
  EXPECT_TRUE(catalog->check(false).clean());
}

TEST(CatalogStore, CheckFindsLostFilesAndRemakesThumbnails) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const Item a = catalog->add_photo(write_image(dir / "a.png", 1, 32, 32), {}).item;
  const Item b = catalog->add_photo(write_image(dir / "b.png", 2, 32, 32), {}).item;

  // A thumbnail lost is not damage; repair makes it again.
  const fs::path thumb = catalog->thumbnail(b);
  fs::remove(thumb);
  const CheckReport no_thumb = catalog->check(false);
  EXPECT_TRUE(no_thumb.clean());
  // b's, and the built-in procedural fabrics' (never asked for yet).
  EXPECT_EQ(no_thumb.missing_thumbnails.front(), "fabric 'plaid' (#6)");
  EXPECT_EQ(no_thumb.missing_thumbnails.back(), "photo 'b' (#" + std::to_string(b.id) + ")");
  EXPECT_EQ(no_thumb.missing_thumbnails.size(), 5u);
  catalog->check(true);
  EXPECT_TRUE(fs::exists(thumb));

  // A stored file lost is reported, and repair cannot bring it back.
  fs::remove(catalog->file_path(*a.file));
  const CheckReport lost = catalog->check(true);
  EXPECT_FALSE(lost.clean());
  ASSERT_EQ(lost.missing_files.size(), 1u);
  EXPECT_NE(lost.missing_files[0].find("photo 'a'"), std::string::npos) << lost.missing_files[0];
  // Adding the same image again brings the file back.
  catalog->add_photo(dir / "a.png", {});
  EXPECT_TRUE(catalog->check(false).clean());

  // A temporary file of a write cut short long ago is swept; a fresh one
  // may belong to an add in progress and is left alone.
  const fs::path shard = catalog->file_path(*b.file).parent_path();
  const fs::path old_tmp = shard / ".x.png.tmp-1", new_tmp = shard / ".y.png.tmp-2";
  write_image(old_tmp.parent_path() / "z.png", 3);
  fs::rename(old_tmp.parent_path() / "z.png", old_tmp);
  fs::last_write_time(old_tmp, fs::file_time_type::clock::now() - std::chrono::hours(1));
  write_image(new_tmp.parent_path() / "w.png", 4);
  fs::rename(new_tmp.parent_path() / "w.png", new_tmp);
  const CheckReport temp = catalog->check(true);
  ASSERT_EQ(temp.temp_files.size(), 1u);
  EXPECT_EQ(temp.temp_files[0], old_tmp);
  EXPECT_FALSE(fs::exists(old_tmp));
  EXPECT_TRUE(fs::exists(new_tmp));
}

}  // namespace
}  // namespace toile::catalog
