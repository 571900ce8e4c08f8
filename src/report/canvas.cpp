#include "report/canvas.h"

#include <algorithm>
#include <cmath>
#include <vector>

#define STB_EASY_FONT_IMPLEMENTATION
#include <stb_easy_font.h>

namespace ccbn::report {
namespace {

/// stb_easy_font's quads (4 vertices of x, y, z, rgba each) as pixel rectangles.
struct GlyphQuad {
    float x0, y0, x1, y1;
};

std::vector<GlyphQuad> glyph_quads(const std::string& text) {
    std::vector<char> buffer(std::max<size_t>(1024, text.size() * 300 * 16));
    std::string copy = text;
    int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    std::vector<GlyphQuad> out;
    const float* v = reinterpret_cast<const float*>(buffer.data());
    for (int q = 0; q < quads; ++q) {
        const float* quad = v + q * 16;  // 4 vertices x (3 floats + 4 bytes)
        out.push_back({quad[0], quad[1], quad[8], quad[9]});
    }
    return out;
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background) {
    image_.width = width;
    image_.height = height;
    image_.rgba.resize(static_cast<size_t>(width) * height * 4);
    for (size_t p = 0; p < image_.rgba.size(); p += 4) {
        image_.rgba[p] = background[0], image_.rgba[p + 1] = background[1], image_.rgba[p + 2] = background[2];
        image_.rgba[p + 3] = 255;
    }
}

Canvas Canvas::wrap(render::Image image) {
    Canvas canvas(0, 0);
    canvas.image_ = std::move(image);
    return canvas;
}

void Canvas::set(int x, int y, Rgb color) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    std::uint8_t* p = &image_.rgba[(static_cast<size_t>(y) * image_.width + x) * 4];
    p[0] = color[0], p[1] = color[1], p[2] = color[2];
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb color) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
        for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) set(x, y, color);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb color, double thickness) {
    // Stamps a disk of the thickness along the segment, half a pixel apart.
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, static_cast<int>(std::ceil(2 * length)));
    const double r = 0.5 * thickness;
    for (int s = 0; s <= steps; ++s) {
        const double t = static_cast<double>(s) / steps, cx = x0 + t * (x1 - x0), cy = y0 + t * (y1 - y0);
        for (int y = static_cast<int>(std::floor(cy - r)); y <= static_cast<int>(std::ceil(cy + r)); ++y)
            for (int x = static_cast<int>(std::floor(cx - r)); x <= static_cast<int>(std::ceil(cx + r)); ++x)
                if (std::hypot(x - cx, y - cy) <= r + 0.25) set(x, y, color);
    }
}

void Canvas::text(int x, int y, const std::string& text, Rgb color, int scale) {
    for (const GlyphQuad& q : glyph_quads(text))
        fill_rect(x + static_cast<int>(q.x0 * scale), y + static_cast<int>(q.y0 * scale),
                  x + static_cast<int>(q.x1 * scale) - 1, y + static_cast<int>(q.y1 * scale) - 1, color);
}

void Canvas::vertical_text(int x, int y, const std::string& text, Rgb color, int scale) {
    // Glyph (u, v) goes to (x + v, y - u): a quarter turn counter-clockwise.
    for (const GlyphQuad& q : glyph_quads(text))
        fill_rect(x + static_cast<int>(q.y0 * scale), y - static_cast<int>(q.x1 * scale) + 1,
                  x + static_cast<int>(q.y1 * scale) - 1, y - static_cast<int>(q.x0 * scale), color);
}

int Canvas::text_width(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

}  // namespace ccbn::report
