# pattern/: garments, pieces, outlines, seams, darts and constraint points;
# the paper's grid discretisation; the readers and writers of .cloth,
# Toile's pattern JSON and the GarmentCode / Garment-Pattern-Generator JSON;
# the sample garments.
toile_module(pattern
  SOURCES pattern/cloth_format.cpp pattern/discretize.cpp pattern/garment.cpp
          pattern/piece_role.cpp pattern/sample_garments.cpp
          pattern/json_reader.cpp pattern/pattern_json.cpp pattern/garmentcode.cpp
          pattern/pattern_file.cpp pattern/dxf_document.cpp pattern/dxf_aama.cpp
          pattern/dxf_aama_writer.cpp pattern/dxf_geometry.cpp
          pattern/cloth_nodes.cpp pattern/freesewing.cpp pattern/auto_sew.cpp
          pattern/auto_sew_edges.cpp
  DEPENDS toile_base toile_geometry Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS pugixml::pugixml)
