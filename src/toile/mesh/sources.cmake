# mesh/: triangle meshes, normals, welding, checks, import (Assimp) and
# export (glTF, OBJ).
toile_module(mesh
  SOURCES mesh/triangle_mesh.cpp mesh/weld.cpp mesh/mesh_check.cpp mesh/mesh_import.cpp
          mesh/mesh_export.cpp mesh/self_intersection.cpp
  DEPENDS toile_base Eigen3::Eigen
  PRIVATE_DEPENDS assimp::assimp nlohmann_json::nlohmann_json)
