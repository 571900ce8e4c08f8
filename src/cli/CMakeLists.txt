# The command line tool: core + render (headless OSMesa snapshots), never ImGui.
add_executable(ccbn
  analyze_command.cpp
  batch_command.cpp
  bench_command.cpp
  cli_common.cpp
  compare_command.cpp
  compare_files.cpp
  compare_section.cpp
  density_command.cpp
  main.cpp
  run_messages.cpp
  sample_job.cpp
  optimizer_options.cpp
  remesh_command.cpp
  remesh_compare.cpp
  rpd_command.cpp
  sample_command.cpp
  snapshot_command.cpp
  subdivide_command.cpp)
target_link_libraries(ccbn PRIVATE ccbn_core ccbn_scene ccbn_report ccbn_headless CLI11::CLI11 nlohmann_json::nlohmann_json)
ccbn_warnings(ccbn)
install(TARGETS ccbn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
