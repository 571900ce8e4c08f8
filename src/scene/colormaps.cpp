#include "scene/colormaps.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ccbn::scene {
namespace {

render::Rgb mix(const render::Rgb& a, const render::Rgb& b, double t) {
    return {float(a[0] + (b[0] - a[0]) * t), float(a[1] + (b[1] - a[1]) * t), float(a[2] + (b[2] - a[2]) * t)};
}

render::Rgb ramp(const render::Rgb* stops, int count, double t) {
    t = std::clamp(t, 0.0, 1.0) * (count - 1);
    int k = std::min(count - 2, static_cast<int>(t));
    return mix(stops[k], stops[k + 1], t - k);
}

}  // namespace

render::Rgb diverging(double t) {
    static const render::Rgb stops[] = {{0.13f, 0.28f, 0.72f}, {0.55f, 0.70f, 0.93f}, {0.97f, 0.97f, 0.97f},
                                        {0.96f, 0.62f, 0.50f}, {0.75f, 0.10f, 0.12f}};
    return ramp(stops, 5, 0.5 * (t + 1));
}

render::Rgb sequential(double t) {
    static const render::Rgb stops[] = {{0.27f, 0.00f, 0.33f}, {0.23f, 0.32f, 0.55f}, {0.13f, 0.57f, 0.55f},
                                        {0.37f, 0.79f, 0.38f}, {0.99f, 0.91f, 0.15f}};
    return ramp(stops, 5, t);
}

render::Rgb valence_color(int valence) {
    switch (valence) {
        case 4: return {0.10f, 0.12f, 0.45f};
        case 5: return {0.30f, 0.55f, 0.90f};
        case 6: return {0.65f, 0.90f, 0.55f};
        case 7: return {0.98f, 0.62f, 0.20f};
        default: return valence >= 8 ? render::Rgb{0.55f, 0.33f, 0.18f} : render::Rgb{0.5f, 0.5f, 0.5f};
    }
}

render::Rgb random_color(int index) {
    std::uint32_t h = static_cast<std::uint32_t>(index) * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    auto channel = [&](int shift) { return 0.45f + 0.5f * ((h >> shift) & 255) / 255.0f; };
    return {channel(0), channel(8), channel(16)};
}

render::Rgb class_color(int k) {
    static const render::Rgb colors[] = {{0.30f, 0.55f, 0.90f}, {0.95f, 0.55f, 0.25f}, {0.45f, 0.78f, 0.40f},
                                         {0.80f, 0.40f, 0.75f}, {0.90f, 0.80f, 0.30f}};
    return colors[((k % 5) + 5) % 5];
}

}  // namespace ccbn::scene
