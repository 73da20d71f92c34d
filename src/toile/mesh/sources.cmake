# mesh/: triangle meshes, normals, import (Assimp), export (glTF, OBJ).
add_library(toile_mesh
  mesh/triangle_mesh.cpp
  mesh/weld.cpp
  mesh/mesh_check.cpp
  mesh/mesh_import.cpp
  mesh/mesh_export.cpp
)
target_include_directories(toile_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_mesh PUBLIC Eigen3::Eigen toile_base
  PRIVATE toile_warnings assimp::assimp nlohmann_json::nlohmann_json)
