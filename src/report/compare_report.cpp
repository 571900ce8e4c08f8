#include "report/compare_report.h"

#include <cstdio>

namespace ccbn::report {
namespace {

std::string number(double v, const char* format = "%.3g") {
    char text[48];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

void write_table(std::ostream& out, const CompareSummary& s) {
    out << "| method | time (s) | capacity rel std | max rel error | valence-6 share | min spacing | mean spacing "
           "| spectral peak (f, power) | power below f = 0.5 |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MethodSummary& m : s.methods)
        out << "| " << m.name << " | " << number(m.seconds, "%.2f") << " | " << number(m.capacity_rel_std) << " | "
            << number(m.capacity_max_rel_err) << " | " << number(100 * m.valence6_share, "%.1f%%") << " | "
            << number(m.min_spacing, "%.3f") << " | " << number(m.mean_spacing, "%.3f") << " | "
            << number(m.peak_frequency, "%.2f") << ", " << number(m.peak_power, "%.2f") << " | "
            << number(m.low_frequency_power, "%.3f") << " |\n";
}

void write_sweep(std::ostream& out, const CompareSummary& s) {
    if (s.sweep_n.empty()) return;
    out << "\n## Capacity std against n\n\n![capacity std against n](capacity_vs_n.png)\n\n| method |";
    for (int n : s.sweep_n) out << " n = " << n << " |";
    out << "\n|---|";
    for (size_t k = 0; k < s.sweep_n.size(); ++k) out << "---:|";
    out << '\n';
    for (size_t m = 0; m < s.methods.size(); ++m) {
        out << "| " << s.methods[m].name << " |";
        for (double v : s.sweep_std[m]) out << ' ' << number(v) << " |";
        out << '\n';
    }
    out << "\nData: `capacity_vs_n.csv`.\n";
}

}  // namespace

void write_compare_markdown(const CompareSummary& s, std::ostream& out) {
    out << "# Sampling comparison: `" << s.mesh << "`, n = " << s.n << "\n\n"
        << "Seed " << s.seed << ", " << s.threads << " threads. Capacities are those of the points' restricted "
        << "power cells (Voronoi cells for the weightless baselines) against the uniform target M / n; "
        << "spacings are relative to d_hex, the nearest-neighbour distance of a hexagonal packing of n points "
        << "on the area; frequencies are in units of 1 / d_hex (DDA, Wei and Wang 2011).\n\n";
    write_table(out, s);
    out << "\nData: `summary.csv`; points: `<method>.ply`.\n\n## Spectra\n\n"
        << "![radial power](radial_power.png)\n\n![anisotropy](anisotropy.png)\n\n"
        << "Data: `radial_power.csv`, `anisotropy.csv`.\n\n| method | DDA spectrum | cells coloured by capacity error "
           "|\n"
        << "|---|---|---|\n";
    for (const MethodSummary& m : s.methods)
        out << "| " << m.name << " | ![" << m.name << " spectrum](" << m.name << "_spectrum.png) | ![" << m.name
            << " cells](" << m.name << "_cells.png) |\n";
    out << "\nThe cell pictures share one colour range (blue: too small, red: too large, white: on target).\n";
    write_sweep(out, s);
}

}  // namespace ccbn::report
