#include "headless/headless_snapshot.h"

#include <cstdio>
#include <memory>

#include "headless/osmesa_context.h"
#include "util/errors.h"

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

std::pair<int, int> parse_image_size(const std::string& text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x')
        throw InputError("--size", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
    if (w < 16 || h < 16 || w > 8192 || h > 8192) throw InputError("--size", "each side must be in [16, 8192]");
    return {w, h};
}

}  // namespace ccbn::headless
