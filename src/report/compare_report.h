#pragma once
// The Markdown page of `ccbn compare`: the table of measures per method and
// the figures written beside it; with --paper, the paper's Section 5 laid
// out as its Figures 11-13 and 8, for uniform and adaptive density, and
// whether the paper's claims hold.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace ccbn::report {

struct MethodSummary {
    std::string name;
    bool external = false;  ///< a point set from a file (--points NAME=FILE), not run here
    double seconds = 0;     ///< NaN for external point sets
    int points = 0;
    double capacity_rel_std = 0, capacity_max_rel_err = 0;
    double valence6_share = 0;
    double min_spacing = 0, mean_spacing = 0;  ///< relative to d_hex
    double peak_frequency = 0, peak_power = 0;  ///< the radial power's maximum
    double low_frequency_power = 0;             ///< mean radial power below f = 0.5
    double effective_nyquist = 0, oscillation = 0;
};

/// One density's comparison; its files are under `prefix` ("" or "uniform/").
struct CompareSummary {
    std::string mesh;
    std::string density;  ///< "uniform", "lfs", ...
    std::string prefix;
    int n = 0;
    std::uint64_t seed = 1;
    int threads = 0;
    std::vector<MethodSummary> methods;
    std::vector<int> sweep_n;                      ///< the n of the sweep (may be empty)
    std::vector<std::vector<double>> sweep_std;    ///< [method][k]: capacity rel std at sweep_n[k] (methods run here)
    std::vector<std::vector<double>> sweep_seconds;  ///< [method][k]: seconds at sweep_n[k]
};

/// report.md for one comparison.
void write_compare_markdown(const CompareSummary& summary, std::ostream& out);

/// report.md of --paper: one section per density, then the paper's claims.
void write_paper_markdown(const std::vector<CompareSummary>& sections, std::ostream& out);

}  // namespace ccbn::report
