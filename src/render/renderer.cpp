#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/offscreen_target.h"
#include "render/shader_program.h"

namespace ccbn::render {

/// A buffer's contents still to be copied to the GPU: a staged scene is
/// uploaded a bounded number of bytes a frame, so that a snapshot of a
/// million cells (about 0.5 GB of arrays) never holds one frame for long.
struct BufferUpload {
    GLuint buffer;
    const char* data;  ///< owned by the staged Scene
    size_t size, done = 0;
};

/// One vertex array with up to three float attributes (location 0, 1, 2)
/// and an optional index buffer. The storage is allocated at once and its
/// contents queued in `uploads`.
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
    GpuArray(const GpuArray&) = delete;
    GpuArray& operator=(const GpuArray&) = delete;

    template <class T>
    void set_indices(const std::vector<T>& indices, std::vector<BufferUpload>& uploads) {
        glBindVertexArray(vao);
        allocate(GL_ELEMENT_ARRAY_BUFFER, 3, indices, uploads);
        indexed = true;
        count = static_cast<GLsizei>(indices.size());
    }
    template <class T>
    void attribute(int location, const std::vector<T>& data, int components, std::vector<BufferUpload>& uploads) {
        glBindVertexArray(vao);
        allocate(GL_ARRAY_BUFFER, location, data, uploads);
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

    /// Gives each buffer at least `other`'s storage (contents undefined).
    void reserve_like(const GpuArray& other) {
        for (int slot = 0; slot < 4; ++slot) {
            if (capacity_[slot] >= other.capacity_[slot]) continue;
            capacity_[slot] = other.capacity_[slot];
            glBindBuffer(GL_COPY_WRITE_BUFFER, buffers[slot]);
            glBufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(capacity_[slot]), nullptr, GL_STATIC_DRAW);
        }
        glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    }

private:
    /// Storage is reallocated only to grow, with room to spare: llvmpipe
    /// takes about 3 ms per MB to allocate a buffer (the pages are faulted in
    /// and cleared) and 0.07 ms per MB to copy into one, and snapshots of one
    /// run have nearly the same size.
    size_t capacity_[4] = {0, 0, 0, 0};

    template <class T>
    void allocate(GLenum target, int slot, const std::vector<T>& data, std::vector<BufferUpload>& uploads) {
        const size_t bytes = data.size() * sizeof(T);
        glBindBuffer(target, buffers[slot]);
        if (bytes > capacity_[slot]) {
            capacity_[slot] = bytes + bytes / 4;
            glBufferData(target, static_cast<GLsizeiptr>(capacity_[slot]), nullptr, GL_STATIC_DRAW);
        }
        if (bytes > 0) uploads.push_back({buffers[slot], reinterpret_cast<const char*>(data.data()), bytes});
    }
};

/// The GPU copy of one scene.
struct GpuScene {
    GpuArray surface, preview, boundaries, wireframe, features, points, color_bar;
    std::vector<std::array<float, 2>> bar_corners;  ///< kept until uploaded
    std::vector<Rgb> bar_colors;

    void reserve_like(const GpuScene& other) {
        surface.reserve_like(other.surface), preview.reserve_like(other.preview);
        boundaries.reserve_like(other.boundaries), wireframe.reserve_like(other.wireframe);
        features.reserve_like(other.features);
        points.reserve_like(other.points), color_bar.reserve_like(other.color_bar);
    }
};

namespace {

/// The layers in draw order, with their vertex counts per primitive.
enum Layer { kSurface, kWireframe, kBoundaries, kFeatures, kPoints, kLayers };
constexpr GLsizei kVerticesPerPrimitive[kLayers] = {3, 2, 2, 2, 1};

GLsizei pieces_of(GLsizei elements, GLsizei per_primitive, GLsizei per_piece) {
    const GLsizei primitives = elements / per_primitive;
    return (primitives + per_piece - 1) / per_piece;
}

using Float2 = std::array<float, 2>;

}  // namespace

struct Renderer::Gpu {
    ShaderProgram surface{"surface"}, points{"points"}, lines{"lines"}, overlay{"overlay"};
    std::unique_ptr<GpuScene> drawn = std::make_unique<GpuScene>(), staged = std::make_unique<GpuScene>();
    std::vector<BufferUpload> uploads;  ///< of the staged scene, in order
    size_t next_upload = 0;
};

Renderer::Renderer() : gpu_(std::make_unique<Gpu>()) {}
Renderer::~Renderer() = default;

void Renderer::set_scene(SceneHandle scene) {
    stage(std::move(scene));
    while (upload_piece(SIZE_MAX)) {
    }
}

void Renderer::stage_scene(SceneHandle scene) {
    const bool first = !scene_;
    stage(std::move(scene));
    // The first scene staged allocates both sets of buffers, in the frame
    // after loading rather than in the middle of the run; later scenes of
    // about the same size allocate nothing.
    if (first && staged_scene_) gpu_->drawn->reserve_like(*gpu_->staged);
}

void Renderer::stage(SceneHandle scene) {
    Gpu& g = *gpu_;
    g.uploads.clear();
    g.next_upload = 0;
    staged_scene_.reset();
    if (!scene || scene->version == uploaded_version_) {
        scene_ = std::move(scene);
        return;
    }
    const Scene& s = *scene;
    GpuScene& gpu = *g.staged;
    gpu.surface.attribute(0, s.surface.positions, 3, g.uploads);
    gpu.surface.attribute(1, s.surface.normals, 3, g.uploads);
    gpu.surface.attribute(2, s.surface.colors, 3, g.uploads);
    gpu.surface.set_indices(s.surface.indices, g.uploads);
    gpu.preview.attribute(0, s.preview.positions, 3, g.uploads);
    gpu.preview.attribute(1, s.preview.normals, 3, g.uploads);
    gpu.preview.attribute(2, s.preview.colors, 3, g.uploads);
    gpu.preview.set_indices(s.preview.indices, g.uploads);
    gpu.boundaries.attribute(0, s.cell_boundaries.endpoints, 3, g.uploads);
    gpu.boundaries.count = static_cast<GLsizei>(s.cell_boundaries.endpoints.size());
    gpu.wireframe.attribute(0, s.wireframe.endpoints, 3, g.uploads);
    gpu.wireframe.count = static_cast<GLsizei>(s.wireframe.endpoints.size());
    gpu.features.attribute(0, s.feature_curves.endpoints, 3, g.uploads);
    gpu.features.count = static_cast<GLsizei>(s.feature_curves.endpoints.size());
    gpu.points.attribute(0, s.points.positions, 3, g.uploads);
    gpu.points.attribute(2, s.points.colors, 3, g.uploads);
    gpu.points.count = static_cast<GLsizei>(s.points.positions.size());

    // The colour bar: a vertical strip of quads at the right edge of the view.
    gpu.bar_corners.clear();
    gpu.bar_colors.clear();
    const auto& ramp = s.color_bar.ramp;
    for (size_t k = 0; k + 1 < ramp.size(); ++k) {
        const float span = kColorBarTop - kColorBarBottom;
        float y0 = kColorBarBottom + span * k / (ramp.size() - 1), y1 = kColorBarBottom + span * (k + 1) / (ramp.size() - 1);
        const float l = kColorBarLeft, r = kColorBarRight;
        Float2 quad[6] = {{l, y0}, {r, y0}, {r, y1}, {l, y0}, {r, y1}, {l, y1}};
        Rgb c[6] = {ramp[k], ramp[k], ramp[k + 1], ramp[k], ramp[k + 1], ramp[k + 1]};
        gpu.bar_corners.insert(gpu.bar_corners.end(), quad, quad + 6);
        gpu.bar_colors.insert(gpu.bar_colors.end(), c, c + 6);
    }
    gpu.color_bar.attribute(0, gpu.bar_corners, 2, g.uploads);
    gpu.color_bar.attribute(2, gpu.bar_colors, 3, g.uploads);
    gpu.color_bar.count = static_cast<GLsizei>(gpu.bar_corners.size());

    staged_scene_ = std::move(scene);
    glBindVertexArray(0);
}

bool Renderer::upload_piece(size_t bytes) {
    if (!staged_scene_) return false;
    Gpu& g = *gpu_;
    while (g.next_upload < g.uploads.size() && bytes > 0) {
        BufferUpload& u = g.uploads[g.next_upload];
        const size_t chunk = std::min(bytes, u.size - u.done);
        glBindBuffer(GL_COPY_WRITE_BUFFER, u.buffer);
        glBufferSubData(GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(u.done), static_cast<GLsizeiptr>(chunk), u.data + u.done);
        u.done += chunk;
        bytes -= chunk;
        if (u.done == u.size) ++g.next_upload;
    }
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    if (g.next_upload < g.uploads.size()) return true;
    std::swap(g.drawn, g.staged);
    g.uploads.clear();
    g.next_upload = 0;
    scene_ = std::move(staged_scene_);
    uploaded_version_ = scene_->version;
    return false;
}

const GpuArray* Renderer::layer_array(int layer, const DrawOptions& options) const {
    const GpuScene& g = *gpu_->drawn;
    switch (layer) {
        case kSurface: return options.show_surface ? &g.surface : nullptr;
        case kWireframe: return options.show_wireframe ? &g.wireframe : nullptr;
        case kBoundaries: return options.show_cell_boundaries ? &g.boundaries : nullptr;
        case kFeatures: return options.show_features ? &g.features : nullptr;
        default: return options.show_points ? &g.points : nullptr;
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

long Renderer::primitive_count(const DrawOptions& options) const {
    long primitives = 0;
    if (scene_)
        for (int layer = 0; layer < kLayers; ++layer)
            if (const GpuArray* array = layer_array(layer, options)) primitives += array->count / kVerticesPerPrimitive[layer];
    return primitives;
}

void Renderer::draw(const Camera& camera, int width, int height, const DrawOptions& options) {
    const int pieces = piece_count(options);
    for (int piece = 0; piece < pieces; ++piece) draw_piece(camera, width, height, options, piece);
}

void Renderer::draw_preview(const Camera& camera, int width, int height, const DrawOptions& options) {
    const GpuArray& preview = gpu_->drawn->preview;
    if (!scene_ || preview.count == 0) return draw(camera, width, height, options);
    begin_frame(width, height, options);
    glEnable(GL_DEPTH_TEST);
    use_program(gpu_->surface, camera, width, height);
    preview.draw(GL_TRIANGLES);
    glBindVertexArray(0);
}

void Renderer::begin_frame(int width, int height, const DrawOptions& options) const {
    glViewport(0, 0, width, height);
    glClearColor(options.background[0], options.background[1], options.background[2], 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::use_program(const ShaderProgram& program, const Camera& camera, int width, int height) const {
    const glm::mat4 view = camera.view();
    const glm::mat4 projection = camera.projection(height > 0 ? float(width) / height : 1.0f);
    program.use();
    glUniformMatrix4fv(program.uniform("view"), 1, GL_FALSE, glm::value_ptr(view));
    glUniformMatrix4fv(program.uniform("projection"), 1, GL_FALSE, glm::value_ptr(projection));
}

void Renderer::draw_piece(const Camera& camera, int width, int height, const DrawOptions& options, int piece) {
    Gpu& g = *gpu_;
    if (piece == 0) begin_frame(width, height, options);
    else glViewport(0, 0, width, height);
    if (!scene_) return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    // A small shift toward the eye keeps lines and points above the surface.
    const float offset = 2e-3f * camera.distance;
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
            use_program(g.surface, camera, width, height);
        } else if (layer == kPoints) {
            use_program(g.points, camera, width, height);
            glUniform1f(g.points.uniform("point_size"), options.point_size);
            glUniform1f(g.points.uniform("eye_offset"), offset);
        } else {
            const Rgb& color = layer == kWireframe  ? options.wireframe_color
                               : layer == kFeatures ? options.feature_color
                                                    : options.boundary_color;
            use_program(g.lines, camera, width, height);
            // Feature curves in front of the cell boundaries that run along them.
            const float shift = layer == kWireframe ? 0.5f : layer == kFeatures ? 1.5f : 1.0f;
            glUniform1f(g.lines.uniform("eye_offset"), shift * offset);
            glUniform3f(g.lines.uniform("line_color"), color[0], color[1], color[2]);
        }
        array->draw_range(mode, first, n);
    }
    if (piece == piece_count(options) - 1 && options.show_color_bar && scene_->color_bar.visible) {
        glDisable(GL_DEPTH_TEST);
        g.overlay.use();
        g.drawn->color_bar.draw(GL_TRIANGLES);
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
