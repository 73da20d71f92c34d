add_executable(toile main.cpp map_command.cpp demo_command.cpp pattern_command.cpp drape_command.cpp
               catalog_command.cpp catalog_refs.cpp)
target_link_libraries(toile PRIVATE toile::core toile_drape toile_render toile_catalog toile_warnings
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
