# toile-studio: the Qt 6 desktop app on top of the core library. The GUI-free
# logic (document edits, mesh drags, preview rendering, snapping) and the
# widgets live in toile_studio_lib so that the QTest tests link them; the
# executable is main.cpp alone (Qt 6 is found in cmake/Dependencies.cmake).
# The 3D fitting workspace draws with the core's offscreen renderer
# (toile_render, EGL) on a render thread and drapes with toile_drape.
add_library(toile_studio_lib STATIC
  asset_library.cpp
  autosave.cpp
  bars.cpp
  control_box.cpp
  document_edits.cpp
  drape_runner.cpp
  fabric_window.cpp
  fitting_view.cpp
  fitting_workspace.cpp
  fitting_workspace_panels.cpp
  image_convert.cpp
  low_priority.cpp
  main_window.cpp
  main_window_menus.cpp
  mapping_documents.cpp
  mapping_workspace.cpp
  mapping_workspace_actions.cpp
  mesh_edit.cpp
  pattern_canvas.cpp
  pattern_edits.cpp
  pattern_workspace.cpp
  pattern_workspace_panels.cpp
  photo_piece.cpp
  piece_fabrics.cpp
  preview.cpp
  recovery.cpp
  screenshot.cpp
  render_service.cpp
  snap_region.cpp
  studio_document.cpp
  theme.cpp
  work_view.cpp
  work_view_drawing.cpp
)
set_target_properties(toile_studio_lib PROPERTIES AUTOMOC ON)
# Alone in its unit-build batch: Qt's `emit` macro breaks oneTBB's headers
# included after Qt's.
set_source_files_properties(low_priority.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
toile_include_root(studio_root studio studio ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(toile_studio_lib PUBLIC ${studio_root})
target_link_libraries(toile_studio_lib
  PUBLIC toile_mapping toile_catalog toile_drape Qt6::Widgets Qt6::Concurrent
  PRIVATE TBB::tbb toile_warnings)

add_executable(toile-studio main.cpp)
target_link_libraries(toile-studio PRIVATE toile_studio_lib toile_warnings)
