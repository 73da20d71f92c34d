# The `toile` command: its subcommands as a library (the fuzz targets parse
# their options too, tests/fuzz), and main().
add_library(toile_cli STATIC arguments.cpp map_command.cpp demo_command.cpp pattern_command.cpp drape_command.cpp
            catalog_command.cpp catalog_refs.cpp)
toile_include_root(cli_root cli cli ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(toile_cli PUBLIC ${cli_root})
target_link_libraries(toile_cli
  PUBLIC toile_mapping toile_drape toile_catalog CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE toile_warnings)
add_executable(toile main.cpp)
target_link_libraries(toile PRIVATE toile_cli toile_warnings)
