# catalog/: the SQLite catalog of photos, fabrics, styles and documents, and
# its content-addressed file store. Nothing in the core depends on it.
add_library(toile_catalog
  catalog/catalog.cpp
  catalog/catalog_json.cpp
  catalog/file_store.cpp
  catalog/ingest.cpp
  catalog/references.cpp
  catalog/sha256.cpp
  catalog/sqlite_catalog.cpp
  catalog/sqlite_schema.cpp
  catalog/transfer.cpp
)
target_include_directories(toile_catalog PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_catalog
  PUBLIC toile_core nlohmann_json::nlohmann_json
  PRIVATE toile_warnings SQLite::SQLite3)
