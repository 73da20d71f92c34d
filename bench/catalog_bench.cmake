add_executable(catalog_bench catalog_bench.cpp)
target_link_libraries(catalog_bench PRIVATE toile_catalog toile_warnings benchmark::benchmark)
target_include_directories(catalog_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
