#include "report/spectrum_picture.h"

#include <algorithm>
#include <cmath>

#include "report/canvas.h"

namespace ccbn::report {

render::Image spectrum_picture(const Spectrum& s, int scale) {
    const int k = s.params.image_size;
    Canvas canvas(k * scale, k * scale, {0, 0, 0});
    if (s.image.size() != static_cast<size_t>(k) * k) {  // fewer than two points have no differentials
        canvas.text(8, 8, "no spectrum: fewer than 2 points", {255, 255, 255});
        return canvas.image();
    }
    for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x) {
            // Rows go up with f_y: the picture's top row is the largest f_y.
            const double p = s.image[static_cast<size_t>(k - 1 - y) * k + x];
            const double level = std::clamp(p / 2.5, 0.0, 1.0);
            const auto grey = static_cast<std::uint8_t>(std::lround(255 * std::sqrt(level) * 0.997));
            canvas.fill_rect(x * scale, y * scale, x * scale + scale - 1, y * scale + scale - 1, {grey, grey, grey});
        }
    return canvas.image();
}

}  // namespace ccbn::report
