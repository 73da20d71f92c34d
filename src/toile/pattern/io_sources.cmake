target_sources(toile_core PRIVATE pattern/json_reader.cpp pattern/pattern_json.cpp pattern/garmentcode.cpp
  pattern/pattern_file.cpp)
