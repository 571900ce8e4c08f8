# The interactive viewer: GLFW window, Dear ImGui panels, libGL.
add_executable(ccbn-viewer
  config_folder.cpp
  density_tool.cpp
  feature_tool.cpp
  headless_fallback.cpp
  history_plot.cpp
  main.cpp
  panel_layout.cpp
  recent_files.cpp
  remesh_panel.cpp
  viewer_app.cpp
  viewer_script.cpp)
target_link_libraries(ccbn-viewer PRIVATE ccbn_core ccbn_render ccbn_scene ccbn_report ccbn_live ccbn_imgui_backends glfw OpenGL::GL CLI11::CLI11)
ccbn_warnings(ccbn-viewer)
add_dependencies(ccbn-viewer ccbn)  # the headless fallback runs the command line beside it
install(TARGETS ccbn-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
