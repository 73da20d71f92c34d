#pragma once
// The SQLite catalog's schema as a list of migrations: migration i takes a
// database from version i to i + 1 (PRAGMA user_version). A new catalog runs
// them all; an older one runs those it lacks, in one transaction.
// docs/formats/catalog.md describes every table.

#include <span>
#include <string_view>

namespace toile::catalog {

/// One migration: SQL scripts run in order.
struct Migration {
  std::span<const std::string_view> scripts;
};

/// The migrations, oldest first; their count is kSchemaVersion.
std::span<const Migration> sqlite_migrations();

/// Fills the full-text index from the tables (after it is emptied).
extern const std::string_view kFillSearchIndex;

/// PRAGMA application_id of a Toile catalog ("Toil").
inline constexpr int kApplicationId = 0x546f696c;

}  // namespace toile::catalog
