toile_module_test(pattern_tests LIBRARIES toile_pattern
                  SOURCES pattern/discretize_test.cpp pattern/garment_test.cpp
                          pattern/cloth_format_test.cpp pattern/piece_role_test.cpp)
toile_module_test(pattern_io_tests LIBRARIES toile_pattern
                  SOURCES pattern/pattern_json_test.cpp pattern/garmentcode_test.cpp
                          pattern/dxf_aama_test.cpp pattern/freesewing_test.cpp
                          pattern/auto_sew_test.cpp)

# Toile's DXF-AAMA against an independent reader and writer: Debian's ezdxf
# (python3-ezdxf, scripts/setup-debian), under Debian's own Python.
find_program(TOILE_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME DxfAama.AnIndependentReaderAndWriterAgree
         COMMAND ${TOILE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pattern/dxf_ezdxf_check.py
                 $<TARGET_FILE:toile> ${PROJECT_SOURCE_DIR}/data/garments
                 ${CMAKE_CURRENT_BINARY_DIR}/dxf_ezdxf_check)
