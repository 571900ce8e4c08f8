#include "headless/osmesa_context.h"

#include <GL/osmesa.h>

#include "render/gl.h"

namespace ccbn::headless {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
    // OSMesa refuses forward-compatible contexts: ask for a plain core profile.
    const int attributes[] = {OSMESA_FORMAT,     OSMESA_RGBA,         OSMESA_DEPTH_BITS, 24,
                              OSMESA_PROFILE,    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw render::GLError("OSMesa could not create an OpenGL 3.3 core context");
    context_ = context;
    buffer_.resize(size_t(width) * height * 4);
    if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(context);
        throw render::GLError("OSMesa could not make its context current");
    }
}

OsMesaContext::~OsMesaContext() {
    glFinish();
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace ccbn::headless
