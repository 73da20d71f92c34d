# catalog/: the SQLite catalog of photos, fabrics, styles and documents, and
# its content-addressed file store. Nothing in the core depends on it.
toile_module(catalog
  SOURCES catalog/catalog.cpp catalog/catalog_json.cpp catalog/file_store.cpp catalog/ingest.cpp
          catalog/references.cpp catalog/sha256.cpp catalog/sqlite_catalog.cpp catalog/sqlite_check.cpp
          catalog/sqlite_schema.cpp catalog/transfer.cpp
  DEPENDS toile_image toile_mapping toile_pattern toile_sim nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS SQLite::SQLite3)
