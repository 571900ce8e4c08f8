#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/offscreen_target.h"
#include "render/shader_program.h"

namespace ccbn::render {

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
    void draw(GLenum mode) const { draw_range(mode, 0, count); }
    /// Elements [first, first + n) (indices when indexed, else vertices).
    void draw_range(GLenum mode, GLsizei first, GLsizei n) const {
        if (n <= 0) return;
        glBindVertexArray(vao);
        if (indexed)
            glDrawElements(mode, n, GL_UNSIGNED_INT, reinterpret_cast<const void*>(sizeof(std::uint32_t) * first));
        else
            glDrawArrays(mode, first, n);
    }
};

namespace {

/// The layers in draw order, with their vertex counts per primitive.
enum Layer { kSurface, kWireframe, kBoundaries, kPoints, kLayers };
constexpr GLsizei kVerticesPerPrimitive[kLayers] = {3, 2, 2, 1};

GLsizei pieces_of(GLsizei elements, GLsizei per_primitive, GLsizei per_piece) {
    const GLsizei primitives = elements / per_primitive;
    return (primitives + per_piece - 1) / per_piece;
}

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

const GpuArray* Renderer::layer_array(int layer, const DrawOptions& options) const {
    const Gpu& g = *gpu_;
    switch (layer) {
        case kSurface: return options.show_surface ? &g.surface_array : nullptr;
        case kWireframe: return options.show_wireframe ? &g.wireframe_array : nullptr;
        case kBoundaries: return options.show_cell_boundaries ? &g.boundary_array : nullptr;
        default: return options.show_points ? &g.point_array : nullptr;
    }
}

int Renderer::piece_count(const DrawOptions& options) const {
    int pieces = 0;
    if (scene_)
        for (int layer = 0; layer < kLayers; ++layer)
            if (const GpuArray* array = layer_array(layer, options))
                pieces += pieces_of(array->count, kVerticesPerPrimitive[layer], primitives_per_piece_);
    return std::max(pieces, 1);
}

void Renderer::draw(const Camera& camera, int width, int height, const DrawOptions& options) {
    const int pieces = piece_count(options);
    for (int piece = 0; piece < pieces; ++piece) draw_piece(camera, width, height, options, piece);
}

void Renderer::draw_piece(const Camera& camera, int width, int height, const DrawOptions& options, int piece) {
    Gpu& g = *gpu_;
    glViewport(0, 0, width, height);
    if (piece == 0) {
        glClearColor(options.background[0], options.background[1], options.background[2], 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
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
    // Find the layer and the range of this piece: the layers in draw order,
    // each cut into runs of primitives_per_piece_.
    int layer = 0, first_piece = 0;
    const GpuArray* array = nullptr;
    for (; layer < kLayers; ++layer) {
        array = layer_array(layer, options);
        const int count = array ? pieces_of(array->count, kVerticesPerPrimitive[layer], primitives_per_piece_) : 0;
        if (piece < first_piece + count) break;
        first_piece += count;
    }
    if (layer < kLayers) {
        const GLsizei per = kVerticesPerPrimitive[layer], step = primitives_per_piece_ * per;
        const GLsizei first = (piece - first_piece) * step, n = std::min(step, array->count - first);
        const GLenum mode = layer == kSurface ? GL_TRIANGLES : layer == kPoints ? GL_POINTS : GL_LINES;
        if (layer == kSurface) {
            set_matrices(g.surface);
        } else if (layer == kPoints) {
            set_matrices(g.points);
            glUniform1f(g.points.uniform("point_size"), options.point_size);
            glUniform1f(g.points.uniform("eye_offset"), offset);
        } else {
            const Rgb& color = layer == kWireframe ? options.wireframe_color : options.boundary_color;
            set_matrices(g.lines);
            glUniform1f(g.lines.uniform("eye_offset"), layer == kWireframe ? 0.5f * offset : offset);
            glUniform3f(g.lines.uniform("line_color"), color[0], color[1], color[2]);
        }
        array->draw_range(mode, first, n);
    }
    if (piece == piece_count(options) - 1 && options.show_color_bar && scene_->color_bar.visible) {
        glDisable(GL_DEPTH_TEST);
        g.overlay.use();
        g.bar_array.draw(GL_TRIANGLES);
        glEnable(GL_DEPTH_TEST);
    }
    glBindVertexArray(0);
}

Image Renderer::draw_offscreen(const Camera& camera, int width, int height, const DrawOptions& options) {
    OffscreenTarget target(width, height);
    draw(camera, width, height, options);
    return target.read();
}

Image Renderer::read_pixels(int width, int height) const { return read_bound_pixels(width, height); }

}  // namespace ccbn::render
