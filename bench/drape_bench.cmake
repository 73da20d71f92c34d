add_executable(drape_bench drape_bench.cpp)
target_link_libraries(drape_bench PRIVATE toile_drape toile_warnings benchmark::benchmark)
target_compile_definitions(drape_bench PRIVATE
  TOILE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
