#pragma once
// The 3D view kept in an offscreen framebuffer and redrawn only when the
// scene, the camera, the size or the draw options change. Every other frame
// is a copy (glBlitFramebuffer), so the panels stay responsive while a large
// scene sits still or waits for the optimizer's next snapshot: software GL
// spends most of a frame on the scene.
//
// A new scene is drawn progressively into a second buffer, a bounded piece a
// frame (Renderer::draw_piece), while the previous picture stays on screen;
// the buffers swap when it is complete (the first scene, with no picture
// before it, puts its bare mesh on screen meanwhile). So a snapshot of 100K
// cells, which takes llvmpipe about 300 ms to draw, costs no single frame
// more than a piece. A change of camera, size or options redraws at once,
// the user is looking at that frame: the whole scene when it is small, else
// the bare mesh (Scene::preview), with the whole scene drawn in pieces
// behind it once the view holds still.
//
// Before that, a staged scene (Renderer::stage_scene) is copied to the GPU
// a bounded amount a frame while nothing is being drawn (GpuLayer); the
// first scene also while the camera moves, as there is nothing else to show.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "render/framebuffer.h"
#include "render/renderer.h"

namespace ccbn::render {

class CachedView {
public:
    /// Draws into the currently bound framebuffer, in the width x height
    /// rectangle whose left edge is at column x (samples must match the
    /// window's; they are read from it). \throw GLError if the buffer cannot be made.
    void draw(Renderer& renderer, const Camera& camera, int x, int width, int height, const DrawOptions& options);
    /// True while a new scene is being drawn: keep the renderer's scene until then.
    bool busy() const { return next_piece_ >= 0; }
    /// True once the picture on screen is the renderer's scene, whole.
    bool shows_scene_of(const Renderer& renderer) const;
    int redraws() const { return redraws_; }
    /// The surface point under pixel (x, y) of the view's rectangle (rows
    /// from the bottom) of the picture on screen, from its depth; none where the
    /// background shows. Drawing leaves the window's own depth unwritten.
    std::optional<glm::vec3> surface_point(int x, int y);
    void set_bytes_per_upload(size_t bytes) { bytes_per_upload_ = bytes > 0 ? bytes : 1; }

private:
    bool same_view(const Camera& camera, int width, int height, const DrawOptions& options) const;
    void finish_redraw(const Renderer& renderer, const Camera& camera, const DrawOptions& options);
    /// One piece of the progressive redraw into back_; the buffers swap after the last.
    void draw_next_piece(Renderer& renderer, const Camera& camera, int width, int height, const DrawOptions& options);
    /// Whether the renderer's scene is small enough to draw whole in one frame.
    static bool fits_in_a_frame(const Renderer& renderer, const DrawOptions& options);
    static std::uint64_t version_of(const Renderer& renderer);

    static constexpr std::uint64_t kNoScene = ~0ull;  ///< the version of no scene (a blank picture)

    Framebuffer front_, back_;  ///< on screen; being drawn
    Framebuffer probe_;         ///< one pixel of front_'s depth, resolved
    int width_ = 0, height_ = 0, samples_ = -1;
    std::uint64_t scene_version_ = kNoScene;  ///< the scene in front_
    Camera camera_;
    DrawOptions options_;
    int next_piece_ = -1;  ///< of the progressive redraw into back_, or -1
    int redraws_ = 0;
    /// Scenes up to this size are redrawn whole when the camera moves (some
    /// 60-80 ms of llvmpipe); larger ones show the preview.
    static constexpr long kPrimitivesDrawnAtOnce = 80000;
    /// In GpuLayer's cost units (bytes copied, storage allocated counted
    /// kAllocationCost times more). With a million-cell run going beside it
    /// on this project's 2-core machine, a frame's upload of 24 MiB took
    /// 35-50 ms of llvmpipe, of 12 MiB at most 28 ms (bunny00, 7000 frames:
    /// 2 frames over 50 ms, both by under 5 ms). The run's first snapshot,
    /// which allocates, was on the GPU 2.6 s after the load.
    size_t bytes_per_upload_ = size_t(12) << 20;
};

}  // namespace ccbn::render
