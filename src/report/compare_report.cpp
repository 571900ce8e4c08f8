#include "report/compare_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccbn::report {
namespace {

std::string number(double v, const char* format = "%.3g") {
    if (std::isnan(v)) return "-";
    char text[48];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

void write_intro(std::ostream& out, const CompareSummary& s) {
    out << "Seed " << s.seed << ", " << s.threads << " threads. Capacities are those of the points' restricted "
        << "power cells (Voronoi cells for the weightless baselines) against the uniform target M / n; "
        << "spacings are relative to d_hex, the nearest-neighbour distance of a hexagonal packing of n points "
        << "on the area; frequencies are in units of 1 / d_hex (DDA, Wei and Wang 2011); nu_eff is the effective "
        << "Nyquist frequency (the radial power stays below 0.1 under it) and Omega the largest |P - 1| above it.\n\n";
}

void write_table(std::ostream& out, const CompareSummary& s) {
    out << "| method | points | time (s) | capacity rel std | max rel error | valence-6 share | min spacing | mean "
           "spacing | spectral peak (f, power) | power below f = 0.5 | nu_eff | Omega |\n"
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MethodSummary& m : s.methods)
        out << "| " << m.name << " | " << m.points << " | " << number(m.seconds, "%.2f") << " | "
            << number(m.capacity_rel_std) << " | " << number(m.capacity_max_rel_err) << " | "
            << number(100 * m.valence6_share, "%.1f%%") << " | " << number(m.min_spacing, "%.3f") << " | "
            << number(m.mean_spacing, "%.3f") << " | " << number(m.peak_frequency, "%.2f") << ", "
            << number(m.peak_power, "%.2f") << " | " << number(m.low_frequency_power, "%.3f") << " | "
            << number(m.effective_nyquist, "%.2f") << " | " << number(m.oscillation, "%.2f") << " |\n";
}

void write_sweep_table(std::ostream& out, const CompareSummary& s, const std::vector<std::vector<double>>& values,
                       const char* format) {
    out << "| method |";
    for (int n : s.sweep_n) out << " n = " << n << " |";
    out << "\n|---|";
    for (size_t k = 0; k < s.sweep_n.size(); ++k) out << "---:|";
    out << '\n';
    for (size_t m = 0; m < values.size(); ++m) {
        out << "| " << s.methods[m].name << " |";
        for (double v : values[m]) out << ' ' << number(v, format) << " |";
        out << '\n';
    }
}

void write_sweep(std::ostream& out, const CompareSummary& s, const char* heading) {
    if (s.sweep_n.empty()) return;
    out << "\n" << heading << " Capacity std against n (the paper's Figure 13)\n\n![capacity std against n](" << s.prefix
        << "capacity_vs_n.png)\n\n";
    write_sweep_table(out, s, s.sweep_std, "%.3g");
    out << "\n" << heading << " Time against n (Figure 8)\n\n![time against n](" << s.prefix << "time_vs_n.png)\n\n";
    write_sweep_table(out, s, s.sweep_seconds, "%.2f");
    out << "\nData: `" << s.prefix << "capacity_vs_n.csv`, `" << s.prefix << "time_vs_n.csv`.\n";
}

/// A column per method, a row per picture: the paper's Figures 11 and 12.
void write_figure_grid(std::ostream& out, const CompareSummary& s) {
    out << "| |";
    for (const MethodSummary& m : s.methods) out << ' ' << m.name << " |";
    out << "\n|---|";
    for (size_t k = 0; k < s.methods.size(); ++k) out << "---|";
    out << '\n';
    const std::pair<const char*, const char*> rows[] = {
        {"points", "_points.png"}, {"cells (capacity error)", "_cells.png"}, {"DDA spectrum", "_spectrum.png"}};
    for (const auto& [label, suffix] : rows) {
        out << "| " << label << " |";
        for (const MethodSummary& m : s.methods)
            out << " ![" << m.name << ' ' << label << "](" << s.prefix << m.name << suffix << ") |";
        out << '\n';
    }
    out << "\nThe cell pictures share one colour range (blue: too small, red: too large, white: on target).\n";
}

void write_section(std::ostream& out, const CompareSummary& s, const char* heading) {
    write_table(out, s);
    out << "\nData: `" << s.prefix << "summary.csv`; points: `" << s.prefix << "<method>.ply`.\n\n";
    write_figure_grid(out, s);
    out << "\n" << heading << " Radial power, anisotropy and pair correlation\n\n![radial power](" << s.prefix
        << "radial_power.png)\n\n![anisotropy](" << s.prefix << "anisotropy.png)\n\n![pair correlation](" << s.prefix
        << "pair_correlation.png)\n\nData: `" << s.prefix << "radial_power.csv`, `" << s.prefix << "anisotropy.csv`, `"
        << s.prefix << "pair_correlation.csv`.\n";
    write_sweep(out, s, heading);
}

const MethodSummary* find(const CompareSummary& s, const std::string& name) {
    for (const MethodSummary& m : s.methods)
        if (m.name == name) return &m;
    return nullptr;
}

/// The paper's methods: ccbn and its four baselines (not random or sample elimination).
bool in_paper(const MethodSummary& m) {
    return !m.external && (m.name == "ccbn" || m.name == "mps" || m.name == "fpo" || m.name == "cvt" || m.name == "capcvt");
}

void write_claims(std::ostream& out, const CompareSummary& s) {
    out << "\nThe paper's claims, " << s.density << " density (among its methods: ccbn, mps, fpo, cvt, capcvt):\n\n";
    const MethodSummary* ccbn = find(s, "ccbn");
    std::vector<const MethodSummary*> others;
    for (const MethodSummary& m : s.methods)
        if (in_paper(m) && m.name != "ccbn") others.push_back(&m);
    if (!ccbn || others.empty()) {
        out << "- (ccbn and at least one baseline are needed)\n";
        return;
    }
    const auto by_std = [](const MethodSummary* a, const MethodSummary* b) { return a->capacity_rel_std < b->capacity_rel_std; };
    const MethodSummary* next = *std::min_element(others.begin(), others.end(), by_std);
    const double orders = std::log10(next->capacity_rel_std / ccbn->capacity_rel_std);
    out << "- ccbn's capacity variance lies orders of magnitude below all others: "
        << (orders >= 2 ? "holds" : "does not hold") << " (ccbn " << number(ccbn->capacity_rel_std) << ", next "
        << next->name << ' ' << number(next->capacity_rel_std) << ": " << number(orders, "%.1f") << " orders)\n";
    std::vector<const MethodSummary*> all = others;
    all.push_back(ccbn);
    const MethodSummary* largest = *std::max_element(all.begin(), all.end(), by_std);
    out << "- MPS has the largest capacity variance: " << (largest->name == "mps" ? "holds" : "does not hold")
        << " (largest: " << largest->name << ' ' << number(largest->capacity_rel_std) << ")\n";
    const MethodSummary* widest = *std::max_element(
        all.begin(), all.end(), [](const MethodSummary* a, const MethodSummary* b) { return a->min_spacing < b->min_spacing; });
    out << "- FPO has the best spacing: " << (widest->name == "fpo" ? "holds" : "does not hold")
        << " (largest minimum spacing: " << widest->name << ' ' << number(widest->min_spacing, "%.3f") << ")\n";
}

}  // namespace

void write_compare_markdown(const CompareSummary& s, std::ostream& out) {
    out << "# Sampling comparison: `" << s.mesh << "`, n = " << s.n << ", " << s.density << " density\n\n";
    write_intro(out, s);
    write_section(out, s, "##");
}

void write_paper_markdown(const std::vector<CompareSummary>& sections, std::ostream& out) {
    if (sections.empty()) return;
    out << "# The paper's comparison (Section 5): `" << sections[0].mesh << "`, n = " << sections[0].n << "\n\n";
    write_intro(out, sections[0]);
    for (const CompareSummary& s : sections) {
        out << "## " << s.density << " density\n\n";
        write_section(out, s, "###");
        out << '\n';
    }
    out << "## Claims\n";
    for (const CompareSummary& s : sections) write_claims(out, s);
}

}  // namespace ccbn::report
