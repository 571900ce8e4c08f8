# The renderer: OpenGL 3.3 core, shaders embedded at build time. It does not
# link a GL library itself: each executable brings its own (libGL or OSMesa).
set(CCBN_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
file(GLOB CCBN_SHADER_FILES ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
add_custom_command(
  OUTPUT ${CCBN_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${CCBN_EMBEDDED_SHADERS}
          -P ${PROJECT_SOURCE_DIR}/third_party/cmake/embed_shaders.cmake
  DEPENDS ${CCBN_SHADER_FILES} ${PROJECT_SOURCE_DIR}/third_party/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

add_library(ccbn_render STATIC
  cached_view.cpp
  camera.cpp
  framebuffer.cpp
  gpu_layer.cpp
  image.cpp
  offscreen_target.cpp
  renderer.cpp
  shader_program.cpp
  stb_image_implementation.cpp
  ${CCBN_EMBEDDED_SHADERS})
if(CCBN_SANITIZE MATCHES "undefined")
  set_source_files_properties(stb_image_implementation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift)
endif()
target_include_directories(ccbn_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ccbn_render PUBLIC ccbn_core glm::glm PRIVATE ccbn::stb nlohmann_json::nlohmann_json)
ccbn_warnings(ccbn_render)
