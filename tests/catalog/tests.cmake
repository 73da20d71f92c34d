# The catalog links its database itself; the tests also open it directly
# to build the version-1 fixture and to read the schema version.
toile_module_test(catalog_tests LIBRARIES toile_catalog SQLite::SQLite3
                  SOURCES catalog/catalog_test.cpp catalog/catalog_faults_test.cpp catalog/sha256_test.cpp
                          catalog/store_test.cpp catalog/references_test.cpp)
