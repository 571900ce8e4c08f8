# Headless rendering: the renderer in an OSMesa context. Linked by the command
# line and the tests, never by the window binary (which uses libGL).
add_library(ccbn_headless STATIC
  headless_snapshot.cpp
  osmesa_context.cpp)
target_include_directories(ccbn_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ccbn_headless PUBLIC ccbn_render PkgConfig::OSMESA)
ccbn_warnings(ccbn_headless)
