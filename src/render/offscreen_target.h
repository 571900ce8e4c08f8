#pragma once
// A framebuffer of any size in GPU memory (colour and depth), bound while it
// lives: screenshots at a resolution other than the window's.
#include "render/image.h"

namespace ccbn::render {

class OffscreenTarget {
public:
    /// Binds the new framebuffer. \throw GLError if it cannot be made.
    OffscreenTarget(int width, int height);
    /// Deletes it and binds the framebuffer that was bound before.
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    /// Its pixels, top row first.
    Image read() const;

private:
    void release();

    int width_, height_;
    int previous_ = 0;
    unsigned framebuffer_ = 0, buffers_[2] = {0, 0};
};

}  // namespace ccbn::render
