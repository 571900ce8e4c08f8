#include "render/cached_view.h"

#include <glm/gtc/matrix_transform.hpp>
#include <utility>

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

std::uint64_t CachedView::version_of(const Renderer& renderer) {
    return renderer.scene() ? renderer.scene()->version : kNoScene;
}

bool CachedView::fits_in_a_frame(const Renderer& renderer, const DrawOptions& options) {
    return renderer.primitive_count(options) <= kPrimitivesDrawnAtOnce;
}

bool CachedView::same_view(const Camera& camera, int width, int height, const DrawOptions& options) const {
    return redraws_ > 0 && width == width_ && height == height_ && same_camera(camera, camera_) &&
           same_options(options, options_);
}

bool CachedView::shows_scene_of(const Renderer& renderer) const {
    return renderer.scene() && !busy() && scene_version_ == version_of(renderer);
}

void CachedView::finish_redraw(const Renderer& renderer, const Camera& camera, const DrawOptions& options) {
    scene_version_ = version_of(renderer);
    camera_ = camera;
    options_ = options;
    next_piece_ = -1;
    ++redraws_;
}

void CachedView::draw(Renderer& renderer, const Camera& camera, int x, int width, int height, const DrawOptions& options) {
    if (width <= 0 || height <= 0) return;
    GLint target = 0, samples = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
    glGetIntegerv(GL_SAMPLES, &samples);
    if (width != width_ || height != height_ || samples != samples_) {
        front_.allocate(width, height, samples);
        back_.allocate(width, height, samples);
        width_ = width, height_ = height, samples_ = samples;
        redraws_ = 0;  // force a draw into the new buffers
    }
    if (!same_view(camera, width, height, options)) {
        // A new scene waits for the camera to hold still, as there is a
        // picture meanwhile; the first has none, so it is copied regardless.
        if (!renderer.scene() && renderer.uploading()) renderer.upload_piece(bytes_per_upload_);
        glBindFramebuffer(GL_FRAMEBUFFER, front_.id());  // at once
        if (fits_in_a_frame(renderer, options)) {
            renderer.draw(camera, width, height, options);
            finish_redraw(renderer, camera, options);
        } else {
            // Too large for one frame: the bare mesh now, the whole scene in
            // pieces behind it while the view stays as it is.
            renderer.draw_preview(camera, width, height, options);
            finish_redraw(renderer, camera, options);
            next_piece_ = 0;
        }
    } else if (busy() || version_of(renderer) != scene_version_) {
        bool preview_drawn = false;
        if (!busy()) {
            next_piece_ = 0;
            // The screen has been blank (a mesh's first scene, still being
            // copied): its bare mesh at once rather than nothing for the
            // hundreds of frames the whole of a million cells takes. The
            // pieces start at the next frame: these are the session's first
            // draws, which software GL compiles its shaders for.
            if (scene_version_ == kNoScene && !fits_in_a_frame(renderer, options)) {
                glBindFramebuffer(GL_FRAMEBUFFER, front_.id());
                renderer.draw_preview(camera, width, height, options);
                preview_drawn = true;
            }
        }
        if (!preview_drawn) draw_next_piece(renderer, camera, width, height, options);
    } else if (renderer.uploading()) {
        renderer.upload_piece(bytes_per_upload_);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, front_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
    glBlitFramebuffer(0, 0, width, height, x, 0, x + width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

void CachedView::draw_next_piece(Renderer& renderer, const Camera& camera, int width, int height,
                                 const DrawOptions& options) {
    glBindFramebuffer(GL_FRAMEBUFFER, back_.id());
    renderer.draw_piece(camera, width, height, options, next_piece_++);
    if (next_piece_ == renderer.piece_count(options)) {
        std::swap(front_, back_);
        finish_redraw(renderer, camera, options);
    }
}

std::optional<glm::vec3> CachedView::surface_point(int x, int y) {
    if (redraws_ == 0 || x < 0 || y < 0 || x >= width_ || y >= height_) return std::nullopt;
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, front_.id());
    int read_x = x, read_y = y;
    if (samples_ > 0) {  // a multisampled buffer cannot be read: resolve the pixel first
        if (!probe_.id()) probe_.allocate(1, 1, 0);  // leaves it bound
        glBindFramebuffer(GL_READ_FRAMEBUFFER, front_.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, probe_.id());
        glBlitFramebuffer(x, y, x + 1, y + 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, probe_.id());
        read_x = read_y = 0;
    }
    float depth = 1;
    glReadPixels(read_x, read_y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    if (!(depth < 1.0f)) return std::nullopt;
    return glm::unProject(glm::vec3(x + 0.5f, y + 0.5f, depth), camera_.view(),
                          camera_.projection(float(width_) / float(height_)), glm::vec4(0, 0, width_, height_));
}

}  // namespace ccbn::render
