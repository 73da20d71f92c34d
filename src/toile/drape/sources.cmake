# drape/: the pipeline pattern + body + fabric → placed → sewn → draped, and
# its outputs.
add_library(toile_drape
  drape/body.cpp
  drape/body_map.cpp
  drape/body_parts.cpp
  drape/drape.cpp
  drape/drape_output.cpp
  drape/drape_quality.cpp
  drape/fit_map.cpp
  drape/placement.cpp
  drape/reference_bodies.cpp
)
target_include_directories(toile_drape PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_drape
  PUBLIC toile_core toile_mesh toile_collide toile_avatar toile_render nlohmann_json::nlohmann_json
  PRIVATE toile_warnings)
