#include "toile/catalog/sqlite_check.hpp"

#include <chrono>
#include <set>

#include "toile/catalog/sqlite_schema.hpp"
#include "toile/error.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

// A temporary file younger than this may belong to an add still writing.
constexpr auto kStaleTempAge = std::chrono::minutes(1);

}  // namespace

void check_database(sqlite::Connection& db, CheckReport& report, bool repair) {
  {
    sqlite::Query q(db.statement("PRAGMA integrity_check"));
    while (q.step()) {
      if (q.text(0) != "ok") report.database_errors.push_back(q.text(0));
    }
  }
  {
    sqlite::Query q(db.statement("PRAGMA foreign_key_check"));
    while (q.step()) {
      report.database_errors.push_back("table " + q.text(0) + " row " + q.text(1) +
                                       " refers to a missing row of " + q.text(2));
    }
  }
  sqlite::Query q(db.statement(
      "SELECT (SELECT count(*) FROM items WHERE id NOT IN (SELECT rowid FROM item_search)) + "
      "(SELECT count(*) FROM item_search WHERE rowid NOT IN (SELECT id FROM items))"));
  q.step();
  report.search_index_stale = q.int64(0) != 0;
  if (report.search_index_stale && repair) {
    db.exec("DELETE FROM item_search");
    db.exec(kFillSearchIndex);
  }
}

void check_store(const FileStore& store, const std::vector<Item>& all,
                 const std::function<void(const Item&)>& make_thumbnail, CheckReport& report,
                 bool repair) {
  std::set<fs::path> files;
  std::set<std::string> thumbnails;
  for (const Item& it : all) {
    const std::string key = thumbnail_key(it);
    if (!key.empty()) thumbnails.insert(key);
    if (it.file) {
      files.insert(store.path(*it.file));
      if (!store.has(*it.file)) {
        report.missing_files.push_back(describe(it) + ": " + store.path(*it.file).string());
        continue;
      }
    }
    if (key.empty()) continue;
    std::error_code ec;
    if (fs::exists(store.thumbnail_path(key), ec)) continue;
    report.missing_thumbnails.push_back(describe(it));
    if (!repair) continue;
    try {
      make_thumbnail(it);
    } catch (const InputError& e) {
      report.missing_files.push_back(describe(it) + ": " + e.what());
    }
  }
  const FileStore::Listing listing = store.scan();
  for (const fs::path& p : listing.files) {
    if (!files.contains(p)) report.orphan_files.push_back(p);
  }
  for (const fs::path& p : listing.thumbnails) {
    if (!thumbnails.contains(FileStore::key_of(p))) report.orphan_thumbnails.push_back(p);
  }
  const auto now = fs::file_time_type::clock::now();
  for (const fs::path& p : listing.temp_files) {
    std::error_code ec;
    const auto written = fs::last_write_time(p, ec);
    if (!ec && now - written > kStaleTempAge) report.temp_files.push_back(p);
  }
  if (!repair) return;
  for (const auto* list : {&report.orphan_files, &report.orphan_thumbnails, &report.temp_files}) {
    for (const fs::path& p : *list) {
      std::error_code ec;
      fs::remove(p, ec);
    }
  }
}

}  // namespace toile::catalog
