#pragma once
// The Markdown page of `ccbn compare`: the table of measures per method and
// the figures written beside it.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace ccbn::report {

struct MethodSummary {
    std::string name;
    double seconds = 0;
    double capacity_rel_std = 0, capacity_max_rel_err = 0;
    double valence6_share = 0;
    double min_spacing = 0, mean_spacing = 0;  ///< relative to d_hex
    double peak_frequency = 0, peak_power = 0;  ///< the radial power's maximum
    double low_frequency_power = 0;             ///< mean radial power below f = 0.5
};

struct CompareSummary {
    std::string mesh;
    int n = 0;
    std::uint64_t seed = 1;
    int threads = 0;
    std::vector<MethodSummary> methods;
    std::vector<int> sweep_n;                     ///< the n of the capacity-std sweep (may be empty)
    std::vector<std::vector<double>> sweep_std;   ///< [method][k]: capacity rel std at sweep_n[k]
};

/// report.md; the figure names are those `ccbn compare` writes.
void write_compare_markdown(const CompareSummary& summary, std::ostream& out);

}  // namespace ccbn::report
