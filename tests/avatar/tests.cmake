toile_module_test(avatar_tests LIBRARIES toile_avatar
                  SOURCES avatar/isosurface_test.cpp avatar/avatar_test.cpp avatar/landmarks_test.cpp
                          avatar/posed_avatar_test.cpp avatar/body_frame_test.cpp)
