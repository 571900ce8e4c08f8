#include "headless/headless_snapshot.h"

#include <memory>

#include "headless/osmesa_context.h"

namespace ccbn::headless {

render::Image render_snapshot(const render::Scene& scene, const SnapshotRequest& request) {
    const int factor = std::max(1, request.supersample);
    const int w = request.width * factor, h = request.height * factor;
    OsMesaContext context(w, h);
    render::Renderer renderer;
    renderer.set_scene(std::make_shared<render::Scene>(scene));
    render::Camera camera = request.camera;
    if (request.fit_camera) camera.fit(scene.bounds_min, scene.bounds_max);
    render::DrawOptions draw = request.draw;
    draw.point_size *= factor;
    renderer.draw(camera, w, h, draw);
    return render::downsampled(renderer.read_pixels(w, h), factor);
}

}  // namespace ccbn::headless
