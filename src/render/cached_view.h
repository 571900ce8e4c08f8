#pragma once
// The 3D view kept in an offscreen framebuffer and redrawn only when the
// scene, the camera, the size or the draw options change. Every other frame
// is a copy (glBlitFramebuffer), so the panels stay responsive while a large
// scene sits still or waits for the optimizer's next snapshot: software GL
// spends most of a frame on the scene.
//
// A new scene is drawn progressively into a second buffer, a bounded piece a
// frame (Renderer::draw_piece), while the previous picture stays on screen;
// the buffers swap when it is complete. So a snapshot of 100K cells, which
// takes llvmpipe about 300 ms to draw, costs no single frame more than a
// piece. A change of camera, size or options redraws at once: the user is
// looking at that frame.
#include <cstdint>

#include "render/framebuffer.h"
#include "render/renderer.h"

namespace ccbn::render {

class CachedView {
public:
    /// Draws into the currently bound framebuffer (samples must match the
    /// window's; they are read from it). \throw GLError if the buffer cannot be made.
    void draw(Renderer& renderer, const Camera& camera, int width, int height, const DrawOptions& options);
    /// True while a new scene is being drawn: keep the renderer's scene until then.
    bool busy() const { return next_piece_ >= 0; }
    int redraws() const { return redraws_; }

private:
    bool same_view(const Camera& camera, int width, int height, const DrawOptions& options) const;
    void finish_redraw(const Renderer& renderer, const Camera& camera, const DrawOptions& options);

    Framebuffer front_, back_;  ///< on screen; being drawn
    int width_ = 0, height_ = 0, samples_ = -1;
    std::uint64_t scene_version_ = ~0ull;  ///< the scene in front_
    Camera camera_;
    DrawOptions options_;
    int next_piece_ = -1;  ///< of the progressive redraw into back_, or -1
    int redraws_ = 0;
};

}  // namespace ccbn::render
