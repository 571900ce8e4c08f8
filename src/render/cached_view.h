#pragma once
// The 3D view kept in an offscreen framebuffer and redrawn only when the
// scene, the camera, the size or the draw options change. Every other frame
// is a copy (glBlitFramebuffer), so the panels stay responsive while a large
// scene sits still or waits for the optimizer's next snapshot: software GL
// spends most of a frame on the scene.
#include <cstdint>

#include "render/renderer.h"

namespace ccbn::render {

class CachedView {
public:
    CachedView() = default;
    ~CachedView();
    CachedView(const CachedView&) = delete;
    CachedView& operator=(const CachedView&) = delete;

    /// Draws into the currently bound framebuffer (samples must match the
    /// window's; they are read from it). \throw GLError if the buffer cannot be made.
    void draw(Renderer& renderer, const Camera& camera, int width, int height, const DrawOptions& options);
    int redraws() const { return redraws_; }

private:
    void allocate(int width, int height, int samples);
    bool unchanged(const Renderer& renderer, const Camera& camera, int width, int height,
                   const DrawOptions& options) const;

    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0, samples_ = -1;
    std::uint64_t scene_version_ = ~0ull;
    Camera camera_;
    DrawOptions options_;
    int redraws_ = 0;
};

}  // namespace ccbn::render
