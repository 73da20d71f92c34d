# mesh/: triangle meshes, normals, import (Assimp), export (glTF, OBJ).
add_library(toile_mesh
  mesh/triangle_mesh.cpp
)
target_include_directories(toile_mesh PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_mesh PUBLIC Eigen3::Eigen PRIVATE toile_warnings)
