#include "toile/catalog/sqlite_schema.hpp"

#include <array>

#include "toile/catalog/catalog.hpp"

namespace toile::catalog {
namespace {

// Version 1: items, their tags, and what each kind adds.
constexpr std::string_view kVersion1 = R"sql(
CREATE TABLE items (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('photo', 'fabric', 'style', 'document')),
  name TEXT NOT NULL,
  title TEXT NOT NULL DEFAULT '',
  file_hash TEXT,
  file_ext TEXT,
  file_bytes INTEGER,
  width INTEGER NOT NULL DEFAULT 0,
  height INTEGER NOT NULL DEFAULT 0,
  source TEXT NOT NULL DEFAULT '',
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now')),
  UNIQUE (kind, name),
  CHECK ((file_hash IS NULL) = (file_ext IS NULL))
);
CREATE INDEX items_by_file ON items (file_hash);
CREATE TABLE tags (
  item_id INTEGER NOT NULL REFERENCES items (id) ON DELETE CASCADE,
  tag TEXT NOT NULL,
  PRIMARY KEY (item_id, tag)
) WITHOUT ROWID;
CREATE INDEX tags_by_tag ON tags (tag);
CREATE TABLE fabrics (
  item_id INTEGER PRIMARY KEY REFERENCES items (id) ON DELETE CASCADE,
  procedural TEXT NOT NULL DEFAULT '',
  ppcm REAL,
  repeat_width_cm REAL,
  repeat_height_cm REAL,
  grain_deg REAL NOT NULL DEFAULT 0,
  composition TEXT NOT NULL DEFAULT '',
  areal_density REAL NOT NULL,
  stretch_warp REAL NOT NULL,
  stretch_weft REAL NOT NULL,
  shear REAL NOT NULL,
  bending REAL NOT NULL,
  damping REAL NOT NULL,
  friction REAL NOT NULL,
  thickness REAL NOT NULL
);
CREATE TABLE styles (
  item_id INTEGER PRIMARY KEY REFERENCES items (id) ON DELETE CASCADE,
  format TEXT NOT NULL
);
CREATE TABLE style_pieces (
  item_id INTEGER NOT NULL REFERENCES styles (item_id) ON DELETE CASCADE,
  ordinal INTEGER NOT NULL,
  garment TEXT NOT NULL,
  piece TEXT NOT NULL,
  width_cm REAL NOT NULL,
  height_cm REAL NOT NULL,
  area_cm2 REAL NOT NULL,
  PRIMARY KEY (item_id, ordinal)
);
CREATE TABLE documents (
  item_id INTEGER PRIMARY KEY REFERENCES items (id) ON DELETE CASCADE,
  type TEXT NOT NULL CHECK (type IN ('mapping', 'drape'))
);
CREATE TABLE document_inputs (
  document_id INTEGER NOT NULL REFERENCES documents (item_id) ON DELETE CASCADE,
  input_id INTEGER NOT NULL REFERENCES items (id) ON DELETE RESTRICT,
  role TEXT NOT NULL,
  PRIMARY KEY (document_id, input_id, role)
);
CREATE INDEX document_inputs_by_input ON document_inputs (input_id);
)sql";

// Version 2: full-text search (FTS5) over names, titles, tags and
// compositions, filled from the version-1 tables.
constexpr std::string_view kVersion2 = R"sql(
CREATE VIRTUAL TABLE item_search USING fts5 (
  name, title, tags, composition,
  tokenize = 'unicode61 remove_diacritics 2',
  prefix = '2 3'
);
)sql";

}  // namespace

const std::string_view kFillSearchIndex = R"sql(
INSERT INTO item_search (rowid, name, title, tags, composition)
SELECT i.id, i.name, i.title,
       COALESCE((SELECT group_concat(tag, ' ') FROM tags t WHERE t.item_id = i.id), ''),
       COALESCE(f.composition, '')
FROM items i LEFT JOIN fabrics f ON f.item_id = i.id;
)sql";

std::span<const Migration> sqlite_migrations() {
  static const std::array<std::string_view, 1> kSteps1 = {kVersion1};
  static const std::array<std::string_view, 2> kSteps2 = {kVersion2, kFillSearchIndex};
  static const std::array<Migration, kSchemaVersion> kMigrations = {{{kSteps1}, {kSteps2}}};
  return kMigrations;
}

}  // namespace toile::catalog
