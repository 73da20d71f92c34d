toile_module_test(render_tests LIBRARIES toile_render toile::opencv
                  SOURCES render/camera_test.cpp render/render_test.cpp)
