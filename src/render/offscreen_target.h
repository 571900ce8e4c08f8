#pragma once
// A framebuffer of any size, bound while it lives: screenshots at a
// resolution other than the window's.
#include "render/framebuffer.h"

namespace ccbn::render {

class OffscreenTarget {
public:
    /// Binds the new framebuffer. \throw GLError if it cannot be made.
    OffscreenTarget(int width, int height);
    /// Binds the framebuffer that was bound before (the buffer goes with it).
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    /// Its pixels, top row first.
    Image read() const;

private:
    int width_, height_;
    int previous_ = 0;
    Framebuffer buffer_;
};

}  // namespace ccbn::render
