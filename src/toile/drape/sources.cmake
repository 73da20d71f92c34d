# drape/: the pipeline pattern + body + fabric → placed → sewn → draped, its
# quality checks and its outputs (glTF, OBJ, renders, fit maps, the report).
toile_module(drape
  SOURCES drape/body.cpp drape/body_map.cpp drape/body_parts.cpp drape/drape.cpp
          drape/drape_output.cpp drape/drape_quality.cpp drape/fit_map.cpp drape/body_placement.cpp
          drape/reference_bodies.cpp drape/layers.cpp
  DEPENDS toile_sim toile_pattern toile_mesh toile_collide toile_avatar toile_render
          toile_geometry nlohmann_json::nlohmann_json)
