#include "render/cached_view.h"

#include <string>

#include "render/gl.h"

namespace ccbn::render {
namespace {

bool same_camera(const Camera& a, const Camera& b) {
    return a.target == b.target && a.distance == b.distance && a.yaw == b.yaw && a.pitch == b.pitch &&
           a.fov_y == b.fov_y && a.up == b.up;
}

bool same_options(const DrawOptions& a, const DrawOptions& b) {
    return a.show_surface == b.show_surface && a.show_cell_boundaries == b.show_cell_boundaries &&
           a.show_points == b.show_points && a.show_wireframe == b.show_wireframe &&
           a.show_color_bar == b.show_color_bar && a.point_size == b.point_size && a.background == b.background &&
           a.boundary_color == b.boundary_color && a.wireframe_color == b.wireframe_color;
}

}  // namespace

CachedView::~CachedView() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void CachedView::allocate(int width, int height, int samples) {
    if (!framebuffer_) {
        glGenFramebuffers(1, &framebuffer_);
        glGenRenderbuffers(1, &color_);
        glGenRenderbuffers(1, &depth_);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GLError("cannot create the " + std::to_string(width) + "x" + std::to_string(height) + " view cache");
    width_ = width, height_ = height, samples_ = samples;
}

bool CachedView::unchanged(const Renderer& renderer, const Camera& camera, int width, int height,
                           const DrawOptions& options) const {
    const std::uint64_t version = renderer.scene() ? renderer.scene()->version : ~0ull;
    return redraws_ > 0 && width == width_ && height == height_ && version == scene_version_ &&
           same_camera(camera, camera_) && same_options(options, options_);
}

void CachedView::draw(Renderer& renderer, const Camera& camera, int width, int height, const DrawOptions& options) {
    if (width <= 0 || height <= 0) return;
    GLint target = 0, samples = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
    glGetIntegerv(GL_SAMPLES, &samples);
    if (width != width_ || height != height_ || samples != samples_) {
        allocate(width, height, samples);
        redraws_ = 0;  // force a draw into the new buffer
    }
    if (!unchanged(renderer, camera, width, height, options)) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        renderer.draw(camera, width, height, options);
        scene_version_ = renderer.scene() ? renderer.scene()->version : ~0ull;
        camera_ = camera;
        options_ = options;
        ++redraws_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

}  // namespace ccbn::render
