#pragma once
// Line plots as PNG-ready images: one or more curves, linear or log axes,
// ticks with labels, a legend. For the curves of `ccbn compare`.
#include <cmath>
#include <string>
#include <vector>

#include "report/canvas.h"

namespace ccbn::report {

struct PlotSeries {
    std::string name;
    std::vector<double> x, y;
    Rgb color;
    bool markers = false;  ///< a dot at each point (few points, e.g. the n sweep)
};

struct LinePlot {
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<PlotSeries> series;
    /// A dashed horizontal reference line (e.g. power 1 of white noise); NaN for none.
    double reference_y = NAN;
};

render::Image draw_line_plot(const LinePlot& plot, int width = 960, int height = 600);

/// Distinct colours for series k = 0, 1, ...
Rgb series_color(int k);

}  // namespace ccbn::report
