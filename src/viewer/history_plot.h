#pragma once
// A convergence plot for the statistics panel: one value per optimizer step,
// on a linear or log10 axis, with its range written on the axis, the current
// value over the curve, and the step and value under the cursor.
#include <vector>

namespace ccbn::viewer {

struct HistoryPlot {
    const char* label;
    std::vector<int> steps;      ///< the step of each value
    std::vector<double> values;  ///< non-positive values are left out on a log axis
    bool log_scale = false;
};

void draw_history_plot(const HistoryPlot& plot, float height);

}  // namespace ccbn::viewer
