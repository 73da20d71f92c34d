add_executable(collide_bench collide_bench.cpp)
target_link_libraries(collide_bench PRIVATE toile_collide toile_warnings benchmark::benchmark)
target_include_directories(collide_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(collide_bench PRIVATE
  TOILE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
