#pragma once
// An owned framebuffer object with a colour (RGBA8) and a depth renderbuffer
// of one size: the view cache's two buffers and the offscreen screenshots.
#include "render/image.h"

namespace ccbn::render {

class Framebuffer {
public:
    Framebuffer() = default;  ///< no GL objects until allocate()
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
    Framebuffer(Framebuffer&& other) noexcept { swap(other); }
    Framebuffer& operator=(Framebuffer&& other) noexcept {
        swap(other);
        return *this;
    }
    void swap(Framebuffer& other) noexcept;

    /// (Re)allocates the storage, multisampled unless samples is 0, and leaves
    /// the framebuffer bound. \throw GLError if it cannot be made.
    void allocate(int width, int height, int samples);
    unsigned id() const { return framebuffer_; }

private:
    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
};

/// The bound read framebuffer's pixels, top row first.
Image read_bound_pixels(int width, int height);

}  // namespace ccbn::render
