# From core results to render scenes (colour maps, cell pieces). No GL.
add_library(ccbn_scene STATIC
  colormaps.cpp
  preview_mesh.cpp
  remesh_scene.cpp
  scene_builder.cpp)
target_include_directories(ccbn_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ccbn_scene PUBLIC ccbn_core ccbn_render)
ccbn_warnings(ccbn_scene)
