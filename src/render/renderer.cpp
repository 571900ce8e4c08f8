#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/gtc/type_ptr.hpp>

#include "render/framebuffer.h"
#include "render/gpu_layer.h"
#include "render/gl.h"
#include "render/offscreen_target.h"
#include "render/shader_program.h"

namespace ccbn::render {

/// The GPU copy of one scene, layer by layer.
struct GpuScene {
    GpuLayer surface{3}, preview{3}, boundaries{2}, wireframe{2}, features{2}, points{1}, color_bar{3};
    std::vector<std::array<float, 2>> bar_corners;  ///< kept until uploaded
    std::vector<Rgb> bar_colors;

    /// A vertical strip of quads at the right edge of the view.
    void stage_color_bar(const std::vector<Rgb>& ramp, long primitives_per_chunk);

    /// Every layer, in the order upload_piece copies them (the scene is drawn only once all are).
    std::array<GpuLayer*, 7> layers() {
        return {&surface, &preview, &boundaries, &wireframe, &features, &points, &color_bar};
    }
};

namespace {

/// The layers in draw order.
enum Layer { kSurface, kWireframe, kBoundaries, kFeatures, kPoints, kLayers };

long pieces_of(long primitives, long per_piece) { return (primitives + per_piece - 1) / per_piece; }

using Float2 = std::array<float, 2>;

template <class T>
const float* floats(const std::vector<T>& v) {
    return v.empty() ? nullptr : reinterpret_cast<const float*>(v.data());
}

LayerData triangles(const TriangleMesh& mesh) {
    LayerData d;
    d.attributes[0] = {floats(mesh.positions), 3};
    d.attributes[1] = {floats(mesh.normals), 3};
    d.attributes[2] = {floats(mesh.colors), 3};
    d.vertex_count = mesh.positions.size();
    d.indexed = true;
    d.indices = mesh.indices.data();
    d.index_count = mesh.indices.size();
    return d;
}

LayerData lines(const LineSet& set) {
    LayerData d;
    d.attributes[0] = {floats(set.endpoints), 3};
    d.vertex_count = set.endpoints.size();
    return d;
}

LayerData points(const PointCloud& cloud) {
    LayerData d;
    d.attributes[0] = {floats(cloud.positions), 3};
    d.attributes[2] = {floats(cloud.colors), 3};  // no normals: location 1 stays off
    d.vertex_count = cloud.positions.size();
    return d;
}

}  // namespace

void GpuScene::stage_color_bar(const std::vector<Rgb>& ramp, long primitives_per_chunk) {
    bar_corners.clear();
    bar_colors.clear();
    for (size_t k = 0; k + 1 < ramp.size(); ++k) {
        const float span = kColorBarTop - kColorBarBottom;
        float y0 = kColorBarBottom + span * k / (ramp.size() - 1), y1 = kColorBarBottom + span * (k + 1) / (ramp.size() - 1);
        const float l = kColorBarLeft, r = kColorBarRight;
        Float2 quad[6] = {{l, y0}, {r, y0}, {r, y1}, {l, y0}, {r, y1}, {l, y1}};
        Rgb c[6] = {ramp[k], ramp[k], ramp[k + 1], ramp[k], ramp[k + 1], ramp[k + 1]};
        bar_corners.insert(bar_corners.end(), quad, quad + 6);
        bar_colors.insert(bar_colors.end(), c, c + 6);
    }
    LayerData bar;
    bar.attributes[0] = {floats(bar_corners), 2};
    bar.attributes[2] = {floats(bar_colors), 3};
    bar.vertex_count = bar_corners.size();
    color_bar.stage(bar, primitives_per_chunk);
}

struct Renderer::Gpu {
    ShaderProgram surface{"surface"}, points{"points"}, lines{"lines"}, overlay{"overlay"};
    std::unique_ptr<GpuScene> drawn = std::make_unique<GpuScene>(), staged = std::make_unique<GpuScene>();
};

Renderer::Renderer() : gpu_(std::make_unique<Gpu>()), primitives_per_chunk_(GpuLayer::kPrimitivesPerChunk) {}
Renderer::~Renderer() = default;

void Renderer::set_scene(SceneHandle scene) {
    stage_scene(std::move(scene));
    while (upload_piece(SIZE_MAX)) {
    }
}

void Renderer::stage_scene(SceneHandle scene) {
    Gpu& g = *gpu_;
    staged_scene_.reset();
    if (!scene || scene->version == uploaded_version_) {
        scene_ = std::move(scene);
        return;
    }
    const Scene& s = *scene;
    GpuScene& gpu = *g.staged;
    gpu.surface.stage(triangles(s.surface), primitives_per_chunk_);
    gpu.preview.stage(triangles(s.preview), primitives_per_chunk_);
    gpu.boundaries.stage(lines(s.cell_boundaries), primitives_per_chunk_);
    gpu.wireframe.stage(lines(s.wireframe), primitives_per_chunk_);
    gpu.features.stage(lines(s.feature_curves), primitives_per_chunk_);
    gpu.points.stage(points(s.points), primitives_per_chunk_);

    gpu.stage_color_bar(s.color_bar.ramp, primitives_per_chunk_);

    staged_scene_ = std::move(scene);
}

bool Renderer::upload_piece(size_t cost) {
    if (!staged_scene_) return false;
    Gpu& g = *gpu_;
    bool done = true;
    for (GpuLayer* layer : g.staged->layers()) {
        if (cost > 0) cost = layer->upload(cost);
        done = done && layer->uploaded();
    }
    if (!done) return true;
    std::swap(g.drawn, g.staged);
    scene_ = std::move(staged_scene_);
    uploaded_version_ = scene_->version;
    return false;
}

const GpuLayer* Renderer::layer_array(int layer, const DrawOptions& options) const {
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
            if (const GpuLayer* array = layer_array(layer, options))
                pieces += static_cast<int>(pieces_of(array->primitives(), primitives_per_piece_));
    return std::max(pieces, 1);
}

long Renderer::primitive_count(const DrawOptions& options) const {
    long primitives = 0;
    if (scene_)
        for (int layer = 0; layer < kLayers; ++layer)
            if (const GpuLayer* array = layer_array(layer, options)) primitives += array->primitives();
    return primitives;
}

void Renderer::draw(const Camera& camera, int width, int height, const DrawOptions& options) {
    const int pieces = piece_count(options);
    for (int piece = 0; piece < pieces; ++piece) draw_piece(camera, width, height, options, piece);
}

void Renderer::draw_preview(const Camera& camera, int width, int height, const DrawOptions& options) {
    const GpuLayer& preview = gpu_->drawn->preview;
    if (!scene_ || preview.primitives() == 0) return draw(camera, width, height, options);
    begin_frame(width, height, options);
    glEnable(GL_DEPTH_TEST);
    use_program(gpu_->surface, camera, width, height);
    preview.draw_all(GL_TRIANGLES);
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

void Renderer::set_fade(const ShaderProgram& program, const Camera& camera, int height, float spacing) const {
    const float pixels_per_unit = 0.5f * float(height) / std::tan(0.5f * camera.fov_y);
    glUniform1f(program.uniform("spacing"), spacing);
    glUniform1f(program.uniform("pixels_per_unit"), pixels_per_unit);
    glUniform2f(program.uniform("fade_pixels"), kFadeGonePixels, kFadeFullPixels);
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
    const GpuLayer* array = nullptr;
    for (; layer < kLayers; ++layer) {
        array = layer_array(layer, options);
        const int count = array ? static_cast<int>(pieces_of(array->primitives(), primitives_per_piece_)) : 0;
        if (piece < first_piece + count) break;
        first_piece += count;
    }
    if (layer < kLayers) {
        const long first = static_cast<long>(piece - first_piece) * primitives_per_piece_;
        const GLenum mode = layer == kSurface ? GL_TRIANGLES : layer == kPoints ? GL_POINTS : GL_LINES;
        if (layer == kSurface) {
            use_program(g.surface, camera, width, height);
        } else if (layer == kPoints) {
            use_program(g.points, camera, width, height);
            set_fade(g.points, camera, height, scene_->points.spacing);
            glUniform1f(g.points.uniform("point_size"), options.point_size);
            glUniform1f(g.points.uniform("eye_offset"), offset);
        } else {
            const Rgb& color = layer == kWireframe  ? options.wireframe_color
                               : layer == kFeatures ? options.feature_color
                                                    : options.boundary_color;
            const LineSet& lines = layer == kWireframe  ? scene_->wireframe
                                   : layer == kFeatures ? scene_->feature_curves
                                                        : scene_->cell_boundaries;
            use_program(g.lines, camera, width, height);
            set_fade(g.lines, camera, height, lines.spacing);
            // Feature curves in front of the cell boundaries that run along them.
            const float shift = layer == kWireframe ? 0.5f : layer == kFeatures ? 1.5f : 1.0f;
            glUniform1f(g.lines.uniform("eye_offset"), shift * offset);
            glUniform3f(g.lines.uniform("line_color"), color[0], color[1], color[2]);
        }
        // Faded lines and points are mixed into the surface under them.
        if (layer != kSurface) glEnable(GL_BLEND), glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        array->draw(mode, first, primitives_per_piece_);
        glDisable(GL_BLEND);
    }
    if (piece == piece_count(options) - 1 && options.show_color_bar && scene_->color_bar.visible) {
        glDisable(GL_DEPTH_TEST);
        g.overlay.use();
        g.drawn->color_bar.draw_all(GL_TRIANGLES);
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
