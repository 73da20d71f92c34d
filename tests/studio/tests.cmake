# The studio (src/studio): GUI-free logic under GoogleTest; the tools, the
# documents and the window under QTest on the offscreen platform; and a
# screenshot of the whole window under xvfb-run on the xcb platform. The
# QTest programs are one source each: no unity build (in one, GCC would
# take the test's file for a header and warn about its anonymous types).
toile_module_test(studio_logic_tests LIBRARIES toile_studio_lib
                  SOURCES studio/studio_logic_test.cpp)

add_executable(studio_gui_tests studio/studio_gui_test.cpp)
set_target_properties(studio_gui_tests PROPERTIES AUTOMOC ON UNITY_BUILD OFF)
target_link_libraries(studio_gui_tests PRIVATE toile_studio_lib toile_warnings Qt6::Test)
target_include_directories(studio_gui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(studio_gui_tests PRIVATE TOILE_SHARED_DATA="${TOILE_SHARED_DATA}")
add_test(NAME studio_gui_tests COMMAND studio_gui_tests)
# The tests give each window its own catalog and recovery folders, and
# QStandardPaths' test mode keeps the settings apart.
set_tests_properties(studio_gui_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/studio/lsan.supp")

# The window as a user sees it: toile-studio --screenshot under a virtual X
# server, then checks of the picture.
toile_module_test(studio_screenshot_tests LIBRARIES toile_image
                  SOURCES studio/studio_screenshot_test.cpp)
target_compile_definitions(studio_screenshot_tests PRIVATE
  TOILE_STUDIO="$<TARGET_FILE:toile-studio>"
  TOILE_LSAN_SUPP="${CMAKE_CURRENT_SOURCE_DIR}/studio/lsan.supp")
add_dependencies(studio_screenshot_tests toile-studio)

# The 3D fitting workspace, on the xcb platform under a virtual X server, as
# on a desktop: the window's composition and the X server share the cores
# with the simulation and the view's render thread (EGL offscreen).
add_executable(studio_fitting_tests studio/studio_fitting_test.cpp)
set_target_properties(studio_fitting_tests PROPERTIES AUTOMOC ON UNITY_BUILD OFF)
target_link_libraries(studio_fitting_tests PRIVATE toile_studio_lib toile_warnings Qt6::Test)
target_include_directories(studio_fitting_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(studio_fitting_tests PRIVATE TOILE_SHARED_DATA="${TOILE_SHARED_DATA}")
add_test(NAME studio_fitting_tests
         COMMAND xvfb-run -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:studio_fitting_tests>)
# A whole drape in the GUI: labelled slow (the sanitizer run leaves it out,
# as it does the drape matrix) and run alone, so no other test loads the
# cores while it measures the window's responsiveness.
set_tests_properties(studio_fitting_tests PROPERTIES TIMEOUT 900 LABELS slow RUN_SERIAL ON ENVIRONMENT
  "QT_QPA_PLATFORM=xcb;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/studio/lsan.supp")

# The pattern workspace: no GL, so the offscreen platform.
add_executable(studio_pattern_tests studio/studio_pattern_test.cpp)
set_target_properties(studio_pattern_tests PROPERTIES AUTOMOC ON UNITY_BUILD OFF)
target_link_libraries(studio_pattern_tests PRIVATE toile_studio_lib toile_warnings Qt6::Test)
target_include_directories(studio_pattern_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(studio_pattern_tests PRIVATE TOILE_SHARED_DATA="${TOILE_SHARED_DATA}")
add_test(NAME studio_pattern_tests COMMAND studio_pattern_tests)
set_tests_properties(studio_pattern_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/studio/lsan.supp")

# Save, Export and the studio's PNGs into every kind of target (a gtest
# program with a QApplication of its own, offscreen).
add_executable(studio_save_tests studio/studio_save_test.cpp)
target_link_libraries(studio_save_tests PRIVATE toile_studio_lib toile_warnings Qt6::Test GTest::gtest)
target_include_directories(studio_save_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(studio_save_tests PRIVATE TOILE_SHARED_DATA="${TOILE_SHARED_DATA}")
add_test(NAME studio_save_tests COMMAND studio_save_tests)
set_tests_properties(studio_save_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/studio/lsan.supp")
