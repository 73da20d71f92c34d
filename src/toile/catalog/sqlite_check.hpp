#pragma once
// `toile catalog check [--repair]`: the database's own integrity and foreign
// key checks and the search index, then the file store against the items
// (missing files and thumbnails, orphans, temporary files of dead adds).
// The caller holds the transaction: a read for a check, the write lock for a
// repair, so that no add is between its file and its row.

#include <functional>
#include <vector>

#include "toile/catalog/catalog.hpp"
#include "toile/catalog/file_store.hpp"
#include "toile/catalog/sqlite_connection.hpp"

namespace toile::catalog {

/// Integrity, foreign keys and the search index; with `repair`, the index
/// is rebuilt.
void check_database(sqlite::Connection& db, CheckReport& report, bool repair);

/// Every item's file and thumbnail against the store; with `repair`, missing
/// thumbnails are made again (`make_thumbnail`) and orphan and stale
/// temporary files removed.
void check_store(const FileStore& store, const std::vector<Item>& all,
                 const std::function<void(const Item&)>& make_thumbnail, CheckReport& report,
                 bool repair);

}  // namespace toile::catalog
