#pragma once
// One picture of a scene, rendered offscreen through OSMesa with the same
// renderer and shaders as the window.
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace ccbn::headless {

struct SnapshotRequest {
    int width = 1280, height = 960;
    int supersample = 2;  ///< render at this multiple and average down (antialiasing)
    bool fit_camera = true;
    render::Camera camera;
    render::DrawOptions draw;
};

render::Image render_snapshot(const render::Scene& scene, const SnapshotRequest& request);

}  // namespace ccbn::headless
