#pragma once
// A small CPU raster for the figures of `ccbn compare` (plots, spectra):
// filled rectangles, antialiased-enough thick lines and text (stb_easy_font).
// No GL: figures are made the same way with or without a display.
#include <array>
#include <cstdint>
#include <string>

#include "render/image.h"

namespace ccbn::report {

using Rgb = std::array<std::uint8_t, 3>;

class Canvas {
public:
    Canvas(int width, int height, Rgb background = {255, 255, 255});
    int width() const { return image_.width; }
    int height() const { return image_.height; }

    void set(int x, int y, Rgb color);
    void fill_rect(int x0, int y0, int x1, int y1, Rgb color);  ///< inclusive corners
    void line(double x0, double y0, double x1, double y1, Rgb color, double thickness = 1);
    /// Text with its top-left corner at (x, y); `scale` multiplies the ~6x12 pixel glyphs.
    void text(int x, int y, const std::string& text, Rgb color, int scale = 2);
    /// Width in pixels of text drawn at `scale`.
    static int text_width(const std::string& text, int scale = 2);
    static int text_height(int scale = 2) { return 12 * scale; }
    /// Text turned 90 degrees (reading upwards), its left end at the bottom (x, y).
    void vertical_text(int x, int y, const std::string& text, Rgb color, int scale = 2);

    const render::Image& image() const { return image_; }
    /// Draws on an existing picture; release() hands it back.
    static Canvas wrap(render::Image image);
    render::Image release() { return std::move(image_); }

private:
    render::Image image_;
};

}  // namespace ccbn::report
