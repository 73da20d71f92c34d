#pragma once
// Helpers of the catalog tests: small images, the store's files, the
// database's header fields.

#include <sqlite3.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <opencv2/core.hpp>

#include "test_util.hpp"
#include "toile/catalog/catalog.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"

namespace toile::catalog::test {

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Add options with a name, a title and tags ("" and none: made by the add).
inline AddOptions opts(std::string name, std::string title = "",
                       std::vector<std::string> tags = {}) {
  AddOptions o;
  o.name = std::move(name);
  o.title = std::move(title);
  o.tags = std::move(tags);
  return o;
}

/// Writes a `w` × `h` image whose pixels depend on `seed` (so different
/// seeds give different bytes) and returns its path.
inline std::filesystem::path write_image(const std::filesystem::path& path, int seed, int w = 8,
                                         int h = 8) {
  cv::Mat bgr(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bgr.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<unsigned char>(seed * 37 + x),
                    static_cast<unsigned char>(seed * 11 + y), static_cast<unsigned char>(seed));
    }
  }
  save_image(path, bgr);
  return path;
}

/// The regular files under `dir` (0 when it does not exist).
inline int count_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return 0;
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    n += e.is_regular_file() ? 1 : 0;
  }
  return n;
}

/// An integer PRAGMA of the database file (user_version, application_id).
inline int pragma(const std::filesystem::path& db_file, const std::string& name) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, ("PRAGMA " + name).c_str(), -1, &stmt, nullptr);
  const int value = sqlite3_step(stmt) == SQLITE_ROW ? sqlite3_column_int(stmt, 0) : -1;
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return value;
}

/// Runs SQL text on the database file (creating it); returns SQLite's error or "".
inline std::string run_sql(const std::filesystem::path& db_file, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(db_file.c_str(), &db);
  char* error = nullptr;
  sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  return message;
}

}  // namespace toile::catalog::test
