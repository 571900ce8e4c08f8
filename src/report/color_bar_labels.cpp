#include "report/color_bar_labels.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "report/canvas.h"

namespace ccbn::report {
namespace {

std::string label(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

}  // namespace

void label_color_bar(render::Image& image, const render::ColorBar& bar) {
    if (!bar.visible) return;
    const int scale = image.height >= 900 ? 3 : 2;
    Canvas canvas = Canvas::wrap(std::move(image));
    const int right = static_cast<int>((render::kColorBarLeft + 1) / 2 * canvas.width()) - 6;
    auto row = [&](float ndc_y) { return static_cast<int>((1 - ndc_y) / 2 * canvas.height()); };
    const double middle = bar.log_scale && bar.low > 0 ? std::sqrt(bar.low * bar.high) : 0.5 * (bar.low + bar.high);
    const float mid_y = 0.5f * (render::kColorBarBottom + render::kColorBarTop);
    const std::pair<double, float> marks[] = {{bar.high, render::kColorBarTop}, {middle, mid_y}, {bar.low, render::kColorBarBottom}};
    for (const auto& [value, y] : marks) {
        const std::string text = label(value);
        canvas.text(right - Canvas::text_width(text, scale), row(y) - Canvas::text_height(scale) / 2, text, {20, 20, 20}, scale);
    }
    image = canvas.release();
}

}  // namespace ccbn::report
