# The core libraries: no Qt, no GUI code. One static library per group of
# modules, so that each links only what it uses (DESIGN.md: mesh ← collide ←
# sim ← drape; render stands alone).
add_library(toile_base file_io.cpp)
target_include_directories(toile_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_base PRIVATE toile_warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/mesh/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/collide/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/avatar/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render/sources.cmake)

# image, warp, mapping, pattern, sim.
add_library(toile_core
  image/color.cpp
  image/hsi.cpp
  image/image_io.cpp
  image/shading.cpp
  warp/control_mesh.cpp
  warp/curve.cpp
  warp/inverse_bilinear_warp.cpp
  warp/sampling_map.cpp
  warp/two_pass_warp.cpp
  mapping/document.cpp
  mapping/fabric.cpp
  mapping/mapper.cpp
  mapping/placement.cpp
  mapping/procedural_fabric.cpp
  mapping/region.cpp
  mapping/region_render.cpp
  mapping/sample_scene.cpp
)
add_library(toile::core ALIAS toile_core)
# Each module of the second half lists its own sources.
include(${CMAKE_CURRENT_SOURCE_DIR}/pattern/sources.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sources.cmake)
target_include_directories(toile_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(toile_core
  PUBLIC toile_base toile_collide toile::opencv TBB::tbb
  PRIVATE toile_warnings pugixml::pugixml nlohmann_json::nlohmann_json PkgConfig::WebP)
target_link_libraries(toile_core PUBLIC Eigen3::Eigen)

# drape/ sits on everything above.
include(${CMAKE_CURRENT_SOURCE_DIR}/drape/sources.cmake)

# catalog/ stands alone beside drape/ (DESIGN.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/catalog/sources.cmake)
