target_sources(toile_core PRIVATE
  pattern/cloth_format.cpp
  pattern/discretize.cpp
  pattern/garment.cpp
  pattern/piece_role.cpp
  pattern/sample_garments.cpp
)
include(${CMAKE_CURRENT_SOURCE_DIR}/pattern/io_sources.cmake)
