#pragma once
// Draws a Scene with OpenGL 3.3 core in whatever context is current (a GLFW
// window or an OSMesa buffer). Holds GPU copies only: the scene drawn, and
// the next one while it is copied in pieces (the viewer spreads a large
// snapshot's copy over frames; a snapshot of the same version is not copied).
#include <cstddef>
#include <memory>

#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace ccbn::render {

class ShaderProgram;

struct DrawOptions {
    bool show_surface = true;
    bool show_cell_boundaries = true;
    bool show_points = true;
    bool show_wireframe = false;
    bool show_color_bar = true;
    bool show_features = true;
    float point_size = 5;  ///< pixels
    Rgb background{1, 1, 1};
    Rgb boundary_color{0.08f, 0.08f, 0.08f};
    Rgb wireframe_color{0.35f, 0.35f, 0.4f};
    Rgb feature_color{0.95f, 0.45f, 0.05f};
};

class Renderer {
public:
    /// \pre a current OpenGL 3.3 core context. \throw GLError.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// The scene to draw, copied to the GPU at once.
    void set_scene(SceneHandle scene);
    /// Starts copying a scene to the GPU in pieces (upload_piece); the
    /// scene drawn stays the previous one until the last piece is copied.
    /// A scene of the version already drawn needs no copy.
    void stage_scene(SceneHandle scene);
    /// Copies more of the staged scene, whole chunks (GpuLayer) while `cost`
    /// lasts (bytes copied, allocations counted kAllocationCost times more),
    /// one at least; after the last it becomes the drawn scene(). True while
    /// some of it is left.
    bool upload_piece(size_t cost);
    bool uploading() const { return staged_scene_ != nullptr; }
    /// The scene drawn: complete on the GPU.
    const SceneHandle& scene() const { return scene_; }
    void draw(const Camera& camera, int width, int height, const DrawOptions& options);
    /// The same drawing cut into pieces of bounded work, for a redraw spread
    /// over several frames: draw_piece(0) clears, and pieces 0 .. count-1 in
    /// order give exactly draw()'s picture.
    int piece_count(const DrawOptions& options) const;
    /// The triangles, segments and points of the layers shown.
    long primitive_count(const DrawOptions& options) const;
    /// The work bound of a piece, in primitives (triangles, segments, points).
    void set_primitives_per_piece(int primitives) { primitives_per_piece_ = primitives > 0 ? primitives : 1; }
    /// The GPU storage's unit (GpuLayer), from the next scene staged on; the
    /// picture does not depend on it.
    void set_primitives_per_chunk(int primitives) { primitives_per_chunk_ = primitives > 0 ? primitives : 1; }
    void draw_piece(const Camera& camera, int width, int height, const DrawOptions& options, int piece);
    /// The scene's preview (Scene::preview, the bare mesh) alone, for frames
    /// where the camera moves; draw() when the scene has none.
    void draw_preview(const Camera& camera, int width, int height, const DrawOptions& options);
    /// The current framebuffer, top row first.
    Image read_pixels(int width, int height) const;
    /// Draws into an offscreen framebuffer of any size and reads it back
    /// (screenshots at a chosen resolution). \throw GLError.
    Image draw_offscreen(const Camera& camera, int width, int height, const DrawOptions& options);

private:
    struct Gpu;
    void begin_frame(int width, int height, const DrawOptions& options) const;  ///< viewport and clear
    void use_program(const ShaderProgram& program, const Camera& camera, int width, int height) const;
    /// The uniforms that fade a layer of lines or points `spacing` apart (scene.h).
    void set_fade(const ShaderProgram& program, const Camera& camera, int height, float spacing) const;
    const class GpuLayer* layer_array(int layer, const DrawOptions& options) const;
    std::unique_ptr<Gpu> gpu_;
    SceneHandle scene_, staged_scene_;
    std::uint64_t uploaded_version_ = ~0ull;
    /// Well under 50 ms of llvmpipe on this project's 2-core machine, even in
    /// its slow hours: a 100K-cell bunny, 1.4M primitives, took 290-300 ms to
    /// draw at 1280x720; in pieces of 60K the longest frame took 37 ms in a
    /// fast hour but 53-60 ms in a slow one, where pieces of 40K took 35-36 ms.
    /// With a million-cell optimizer step running beside it, 40K-primitive
    /// frames took 50-80 ms now and then (25 of 9000 frames over 50 ms).
    int primitives_per_piece_ = 30000;
    int primitives_per_chunk_;
};

}  // namespace ccbn::render
