#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl.h"
#include "render/shader_program.h"

namespace ccbn::render {
namespace {

/// One vertex array with up to three float attributes (location 0, 1, 2)
/// and an optional index buffer.
struct GpuArray {
    GLuint vao = 0;
    GLuint buffers[4] = {0, 0, 0, 0};
    GLsizei count = 0;
    bool indexed = false;

    GpuArray() {
        glGenVertexArrays(1, &vao);
        glGenBuffers(4, buffers);
    }
    ~GpuArray() {
        glDeleteBuffers(4, buffers);
        glDeleteVertexArrays(1, &vao);
    }
    void set_indices(const std::vector<std::uint32_t>& indices) {
        glBindVertexArray(vao);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[3]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(std::uint32_t),
                     indices.empty() ? nullptr : indices.data(), GL_STATIC_DRAW);
        indexed = true;
        count = static_cast<GLsizei>(indices.size());
    }
    template <class T>
    void attribute(int location, const std::vector<T>& data, int components) {
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, buffers[location]);
        glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(T), data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
        if (data.empty()) {
            glDisableVertexAttribArray(location);
        } else {
            glEnableVertexAttribArray(location);
            glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
        }
    }
    void draw(GLenum mode) const {
        if (count == 0) return;
        glBindVertexArray(vao);
        if (indexed) glDrawElements(mode, count, GL_UNSIGNED_INT, nullptr);
        else glDrawArrays(mode, 0, count);
    }
};

using Float2 = std::array<float, 2>;

}  // namespace

struct Renderer::Gpu {
    ShaderProgram surface{"surface"}, points{"points"}, lines{"lines"}, overlay{"overlay"};
    GpuArray surface_array, boundary_array, wireframe_array, point_array, bar_array;
    float scene_size = 1;
};

Renderer::Renderer() : gpu_(std::make_unique<Gpu>()) {}
Renderer::~Renderer() = default;

void Renderer::set_scene(SceneHandle scene) {
    scene_ = std::move(scene);
    if (!scene_ || scene_->version == uploaded_version_) return;
    const Scene& s = *scene_;
    Gpu& g = *gpu_;
    g.surface_array.attribute(0, s.surface.positions, 3);
    g.surface_array.attribute(1, s.surface.normals, 3);
    g.surface_array.attribute(2, s.surface.colors, 3);
    g.surface_array.set_indices(s.surface.indices);
    g.boundary_array.attribute(0, s.cell_boundaries.endpoints, 3);
    g.boundary_array.count = static_cast<GLsizei>(s.cell_boundaries.endpoints.size());
    g.wireframe_array.attribute(0, s.wireframe.endpoints, 3);
    g.wireframe_array.count = static_cast<GLsizei>(s.wireframe.endpoints.size());
    g.point_array.attribute(0, s.points.positions, 3);
    g.point_array.attribute(2, s.points.colors, 3);
    g.point_array.count = static_cast<GLsizei>(s.points.positions.size());

    // The colour bar: a vertical strip of quads at the right edge of the view.
    std::vector<Float2> bar;
    std::vector<Rgb> bar_colors;
    const auto& ramp = s.color_bar.ramp;
    for (size_t k = 0; k + 1 < ramp.size(); ++k) {
        const float span = kColorBarTop - kColorBarBottom;
        float y0 = kColorBarBottom + span * k / (ramp.size() - 1), y1 = kColorBarBottom + span * (k + 1) / (ramp.size() - 1);
        const float l = kColorBarLeft, r = kColorBarRight;
        Float2 quad[6] = {{l, y0}, {r, y0}, {r, y1}, {l, y0}, {r, y1}, {l, y1}};
        Rgb c[6] = {ramp[k], ramp[k], ramp[k + 1], ramp[k], ramp[k + 1], ramp[k + 1]};
        bar.insert(bar.end(), quad, quad + 6);
        bar_colors.insert(bar_colors.end(), c, c + 6);
    }
    g.bar_array.attribute(0, bar, 2);
    g.bar_array.attribute(2, bar_colors, 3);
    g.bar_array.count = static_cast<GLsizei>(bar.size());

    float size = 0;
    for (int k = 0; k < 3; ++k) size = std::max(size, s.bounds_max[k] - s.bounds_min[k]);
    g.scene_size = size > 0 ? size : 1;
    uploaded_version_ = s.version;
}

void Renderer::draw(const Camera& camera, int width, int height, const DrawOptions& options) {
    Gpu& g = *gpu_;
    glViewport(0, 0, width, height);
    glClearColor(options.background[0], options.background[1], options.background[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!scene_) return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    const glm::mat4 view = camera.view();
    const glm::mat4 projection = camera.projection(height > 0 ? float(width) / height : 1.0f);
    // A small shift toward the eye keeps lines and points above the surface.
    const float offset = 2e-3f * camera.distance;

    auto set_matrices = [&](const ShaderProgram& p) {
        p.use();
        glUniformMatrix4fv(p.uniform("view"), 1, GL_FALSE, glm::value_ptr(view));
        glUniformMatrix4fv(p.uniform("projection"), 1, GL_FALSE, glm::value_ptr(projection));
    };
    if (options.show_surface) {
        set_matrices(g.surface);
        g.surface_array.draw(GL_TRIANGLES);
    }
    auto draw_lines = [&](const GpuArray& array, const Rgb& color, float shift) {
        set_matrices(g.lines);
        glUniform1f(g.lines.uniform("eye_offset"), shift);
        glUniform3f(g.lines.uniform("line_color"), color[0], color[1], color[2]);
        array.draw(GL_LINES);
    };
    if (options.show_wireframe) draw_lines(g.wireframe_array, options.wireframe_color, 0.5f * offset);
    if (options.show_cell_boundaries) draw_lines(g.boundary_array, options.boundary_color, offset);
    if (options.show_points) {
        set_matrices(g.points);
        glUniform1f(g.points.uniform("point_size"), options.point_size);
        glUniform1f(g.points.uniform("eye_offset"), offset);
        g.point_array.draw(GL_POINTS);
    }
    if (options.show_color_bar && scene_->color_bar.visible) {
        glDisable(GL_DEPTH_TEST);
        g.overlay.use();
        g.bar_array.draw(GL_TRIANGLES);
        glEnable(GL_DEPTH_TEST);
    }
    glBindVertexArray(0);
}

Image Renderer::draw_offscreen(const Camera& camera, int width, int height, const DrawOptions& options) {
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    GLuint framebuffer = 0, buffers[2] = {0, 0};
    glGenFramebuffers(1, &framebuffer);
    glGenRenderbuffers(2, buffers);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers[1]);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    Image image;
    if (complete) {
        draw(camera, width, height, options);
        image = read_pixels(width, height);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    glDeleteRenderbuffers(2, buffers);
    glDeleteFramebuffers(1, &framebuffer);
    if (!complete) throw GLError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " offscreen framebuffer");
    return image;
}

Image Renderer::read_pixels(int width, int height) const {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    return flipped_vertically(image);
}

}  // namespace ccbn::render
