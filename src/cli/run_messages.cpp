#include "run_messages.h"

#include <iomanip>
#include <sstream>

namespace ccbn::cli {

std::string progress_line(const SampleStep& s) {
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "[" << std::setw(7) << s.elapsed << "s] " << std::left << std::setw(13)
         << s.phase << std::right << " step " << std::setw(4) << s.step << std::scientific << std::setprecision(2);
    if (s.state)
        line << "  capacity rel std " << s.capacity_rel_std << "  max rel err " << s.state->capacity_max_rel_err
             << "  |grad_x F| " << s.state->position_gradient_norm;
    return line.str();
}

std::string summary_line(const SampleResult& result, const PointSetAnalysis& analysis, const std::string& output) {
    std::ostringstream line;
    line << std::setprecision(3) << "ccbn: " << result.points.size() << " " << to_string(result.method) << " points in "
         << result.seconds << " s, capacity rel std " << analysis.capacity.relative_std << ", max rel err "
         << analysis.capacity.max_relative_error << ", valence-6 share " << analysis.valence.share(6) << " -> " << output;
    return line.str();
}

}  // namespace ccbn::cli
