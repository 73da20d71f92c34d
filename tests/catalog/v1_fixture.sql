-- A catalog as version 1 of the schema wrote it (docs/formats/catalog.md):
-- two built-in fabrics, a fabric of the user's with tags and a composition,
-- and a photo whose file is not in the store. Written by hand, not by the
-- code under test, so that the migration is tested against what an older
-- toile left on disk.
PRAGMA application_id = 1416587628;
PRAGMA user_version = 1;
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

INSERT INTO items (id, kind, name, title, source, created) VALUES
  (1, 'fabric', 'denim', 'Denim', 'built-in', '2026-01-05T10:00:00Z'),
  (2, 'fabric', 'plaid', 'Plaid', 'built-in', '2026-01-05T10:00:00Z'),
  (3, 'fabric', 'summer-linen', 'Summer linen', 'procedural:stripes', '2026-02-01T09:30:00Z');
INSERT INTO tags (item_id, tag) VALUES
  (1, 'built-in'), (1, 'preset'), (2, 'built-in'), (2, 'procedural'),
  (3, 'light'), (3, 'summer');
INSERT INTO fabrics (item_id, procedural, ppcm, grain_deg, composition, areal_density,
                     stretch_warp, stretch_weft, shear, bending, damping, friction, thickness)
VALUES
  (1, '', NULL, 0, 'cotton', 373, 1014, 205, 53.4, 64.2e-6, 1e-4, 0.5, 0.7e-3),
  (2, 'plaid', NULL, 0, '', 120, 2027, 2002, 19.2, 51.7e-6, 1e-4, 0.4, 0.25e-3),
  (3, 'stripes', 30, 5, '100% linen', 150, 1500, 1400, 20, 40e-6, 1e-4, 0.45, 0.3e-3);
