find_package(benchmark REQUIRED)

add_executable(mapping_bench mapping_bench.cpp)
target_link_libraries(mapping_bench PRIVATE toile_mapping toile_warnings benchmark::benchmark)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/collide_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/peer.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/drape_bench.cmake)

add_executable(studio_drag_bench studio_drag_bench.cpp)
target_link_libraries(studio_drag_bench PRIVATE toile_studio_lib toile_warnings benchmark::benchmark)
include(${CMAKE_CURRENT_SOURCE_DIR}/catalog_bench.cmake)
