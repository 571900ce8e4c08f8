# What the viewer keeps between runs, reads of folders and writes of its
# frame times: plain C++, no GL or ImGui, so the tests link it too.
add_library(ccbn_viewer_files STATIC
  config_folder.cpp
  folder_listing.cpp
  frame_log.cpp
  recent_files.cpp)
target_include_directories(ccbn_viewer_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ccbn_viewer_files PUBLIC ccbn_core)
ccbn_warnings(ccbn_viewer_files)

# The interactive viewer: GLFW window, Dear ImGui panels, libGL.
add_executable(ccbn-viewer
  density_tool.cpp
  feature_tool.cpp
  file_browser.cpp
  headless_fallback.cpp
  history_plot.cpp
  main.cpp
  panel_layout.cpp
  remesh_panel.cpp
  viewer_app.cpp
  viewer_script.cpp)
target_link_libraries(ccbn-viewer PRIVATE ccbn_viewer_files ccbn_core ccbn_render ccbn_scene ccbn_report ccbn_live ccbn_imgui_backends glfw OpenGL::GL CLI11::CLI11)
ccbn_warnings(ccbn-viewer)
add_dependencies(ccbn-viewer ccbn)  # the headless fallback runs the command line beside it
install(TARGETS ccbn-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
