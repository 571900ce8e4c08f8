#pragma once
// Shader sources from shaders/, compiled into the binary by the build.
#include <map>
#include <string>

namespace ccbn::render {

/// File name (e.g. "surface.vert") -> GLSL source.
const std::map<std::string, std::string>& embedded_shaders();

}  // namespace ccbn::render
