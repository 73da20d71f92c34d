add_executable(drape_bench drape_bench.cpp)
target_link_libraries(drape_bench PRIVATE toile_drape toile_warnings benchmark::benchmark)
target_compile_definitions(drape_bench PRIVATE
  TOILE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

# The drape gallery (`make gallery`): every dataset pattern and sample on
# every body, contact sheets and docs/gallery.md.
add_executable(drape_gallery gallery.cpp)
target_link_libraries(drape_gallery PRIVATE toile_drape toile_image toile_warnings)
target_compile_definitions(drape_gallery PRIVATE
  TOILE_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data" TOILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
