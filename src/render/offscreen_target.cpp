#include "render/offscreen_target.h"

#include "render/gl.h"

namespace ccbn::render {

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    previous_ = previous;
    try {
        buffer_.allocate(width, height, 0);
    } catch (...) {
        glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_));
        throw;
    }
}

OffscreenTarget::~OffscreenTarget() { glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_)); }

Image OffscreenTarget::read() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, buffer_.id());
    return read_bound_pixels(width_, height_);
}

}  // namespace ccbn::render
