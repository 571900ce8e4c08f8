# The optimizer on a background thread with immutable snapshots (no GL).
add_library(ccbn_live STATIC
  background_release.cpp
  live_optimization.cpp)
target_include_directories(ccbn_live PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ccbn_live PUBLIC ccbn_core ccbn_scene Threads::Threads)
ccbn_warnings(ccbn_live)
