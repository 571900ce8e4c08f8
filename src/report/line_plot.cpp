#include "report/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccbn::report {
namespace {

constexpr Rgb kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGrey{120, 120, 120};

/// Maps data values to pixels along one axis, linear or log10.
struct Axis {
    double lo, hi;
    bool log;
    int p0, p1;  ///< pixels of lo and hi
    double value(double v) const { return log ? std::log10(v) : v; }
    double pixel(double v) const { return p0 + (value(v) - lo) / (hi - lo) * (p1 - p0); }
};

/// Nice ticks (1, 2, 5 x 10^k apart) for a linear range, decades for a log one.
std::vector<double> ticks(const Axis& a) {
    std::vector<double> out;
    if (a.log) {
        for (int e = static_cast<int>(std::ceil(a.lo - 1e-9)); e <= static_cast<int>(std::floor(a.hi + 1e-9)); ++e)
            out.push_back(std::pow(10.0, e));
        return out;
    }
    const double raw = (a.hi - a.lo) / 6, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / magnitude < 1.5 ? magnitude : raw / magnitude < 3.5 ? 2 * magnitude : 5 * magnitude;
    for (double t = std::ceil(a.lo / step) * step; t <= a.hi + 1e-9 * step; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0 : t);
    return out;
}

std::string tick_label(double v, bool log) {
    char text[32];
    if (log) std::snprintf(text, sizeof text, "1e%d", static_cast<int>(std::lround(std::log10(v))));
    else std::snprintf(text, sizeof text, "%g", v);
    return text;
}

/// The data range of all series along x or y, padded a little (linear) or to decades (log).
std::pair<double, double> data_range(const LinePlot& plot, bool along_x, bool log, double reference) {
    double lo = INFINITY, hi = -INFINITY;
    for (const PlotSeries& s : plot.series)
        for (double v : along_x ? s.x : s.y)
            if (std::isfinite(v) && (!log || v > 0)) lo = std::min(lo, log ? std::log10(v) : v), hi = std::max(hi, log ? std::log10(v) : v);
    if (!along_x && std::isfinite(reference)) lo = std::min(lo, reference), hi = std::max(hi, reference);
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-12) lo -= 0.5, hi += 0.5;
    if (log) return {std::floor(lo), std::ceil(hi)};
    const double pad = along_x ? 0 : 0.05 * (hi - lo);
    return {lo - pad, hi + pad};
}

}  // namespace

Rgb series_color(int k) {
    static const Rgb palette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {255, 127, 14},
                                  {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}};
    return palette[k % 8];
}

render::Image draw_line_plot(const LinePlot& plot, int width, int height) {
    Canvas canvas(width, height);
    const int left = 110, right = width - 30, top = 50, bottom = height - 70;
    auto [x_lo, x_hi] = data_range(plot, true, plot.log_x, NAN);
    auto [y_lo, y_hi] = data_range(plot, false, plot.log_y, plot.reference_y);
    Axis ax{x_lo, x_hi, plot.log_x, left, right}, ay{y_lo, y_hi, plot.log_y, bottom, top};

    for (double t : ticks(ax)) {
        int px = static_cast<int>(std::lround(ax.pixel(t)));
        canvas.fill_rect(px, top, px, bottom, kGrid);
        std::string label = tick_label(t, ax.log);
        canvas.text(px - Canvas::text_width(label) / 2, bottom + 8, label, kBlack);
    }
    for (double t : ticks(ay)) {
        int py = static_cast<int>(std::lround(ay.pixel(t)));
        canvas.fill_rect(left, py, right, py, kGrid);
        std::string label = tick_label(t, ay.log);
        canvas.text(left - 8 - Canvas::text_width(label), py - 8, label, kBlack);
    }
    if (std::isfinite(plot.reference_y)) {
        int py = static_cast<int>(std::lround(ay.pixel(plot.reference_y)));
        for (int x = left; x < right; x += 12) canvas.fill_rect(x, py, std::min(x + 5, right), py, kGrey);
    }
    canvas.fill_rect(left, bottom, right, bottom, kBlack);
    canvas.fill_rect(left, top, left, bottom, kBlack);

    for (const PlotSeries& s : plot.series) {
        bool has_previous = false;
        double px = 0, py = 0;
        for (size_t k = 0; k < s.x.size(); ++k) {
            if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]) || (plot.log_x && s.x[k] <= 0) ||
                (plot.log_y && s.y[k] <= 0)) {
                has_previous = false;
                continue;
            }
            double x = ax.pixel(s.x[k]), y = std::clamp(ay.pixel(s.y[k]), double(top), double(bottom));
            if (has_previous) canvas.line(px, py, x, y, s.color, 2.5);
            if (s.markers) canvas.line(x, y, x, y, s.color, 9);
            px = x, py = y, has_previous = true;
        }
    }
    // Legend, top right.
    int ly = top + 10;
    for (const PlotSeries& s : plot.series) {
        int tw = Canvas::text_width(s.name);
        canvas.fill_rect(right - tw - 50, ly + 10, right - tw - 20, ly + 13, s.color);
        canvas.text(right - tw - 10, ly, s.name, kBlack);
        ly += Canvas::text_height() + 4;
    }
    canvas.text(left + (right - left - Canvas::text_width(plot.title, 3)) / 2, 10, plot.title, kBlack, 3);
    canvas.text(left + (right - left - Canvas::text_width(plot.x_label)) / 2, height - 32, plot.x_label, kBlack);
    canvas.vertical_text(12, top + (bottom - top + Canvas::text_width(plot.y_label)) / 2, plot.y_label, kBlack);
    return canvas.image();
}

}  // namespace ccbn::report
