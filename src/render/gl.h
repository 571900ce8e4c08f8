#pragma once
// The one place that includes OpenGL. Functions are linked directly: the
// window binary links libGL (GLX), the headless command line links libOSMesa,
// which exports the same entry points; one process never loads both.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

namespace ccbn::render {

class GLError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace ccbn::render
