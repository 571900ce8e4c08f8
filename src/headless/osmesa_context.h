#pragma once
// A headless OpenGL 3.3 core context in memory (OSMesa, software rendering).
// Only the command line links OSMesa; the window binary uses libGL.
#include <vector>

#include "render/image.h"

namespace ccbn::headless {

class OsMesaContext {
public:
    /// \throw render::GLError when OSMesa cannot give a 3.3 core context.
    OsMesaContext(int width, int height);
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }

private:
    void* context_ = nullptr;
    int width_, height_;
    std::vector<unsigned char> buffer_;
};

}  // namespace ccbn::headless
