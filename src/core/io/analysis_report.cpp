#include "io/analysis_report.h"

#include <iomanip>


namespace ccbn {
namespace {

void write_curve_csv(std::ostream& out, const char* header, const std::vector<double>& x, const std::vector<double>& y) {
    out << header << '\n' << std::setprecision(10);
    for (size_t k = 0; k < x.size(); ++k) out << x[k] << ',' << y[k] << '\n';
}

}  // namespace

nlohmann::json valence_shares_json(const ValenceHistogram& h) {
    return {{"4-", h.share_at_most(4)}, {"5", h.share(5)}, {"6", h.share(6)}, {"7", h.share(7)}, {"8+", h.share_at_least(8)}};
}

nlohmann::json analysis_json(const PointSetAnalysis& a) {
    nlohmann::json valence = nlohmann::json::object();
    for (size_t v = 0; v < a.valence.count.size(); ++v)
        if (a.valence.count[v] > 0) valence[std::to_string(v)] = a.valence.count[v];
    nlohmann::json j = {
        {"points", a.points},
        {"capacity_rel_std", a.capacity.relative_std},
        {"capacity_max_rel_err", a.capacity.max_relative_error},
        {"empty_cells", a.capacity.empty_cells},
        {"valence_histogram", valence},
        {"valence_shares", valence_shares_json(a.valence)},
        {"hexagonal_spacing", a.spacing.hexagonal_spacing},
        {"min_spacing_rel", a.spacing.min_relative},
        {"mean_spacing_rel", a.spacing.mean_relative},
        // Schloemer's names for the last two: the smallest and the mean nearest-neighbour distance over d_hex.
        {"normalized_min_distance", a.spacing.min_relative},
        {"normalized_mean_min_distance", a.spacing.mean_relative},
        {"pair_correlation", {{"radius_unit", "local spacing"}, {"radius", a.pair_correlation.radius},
                              {"value", a.pair_correlation.value}}},
    };
    if (!a.spectrum.radial_power.empty())
        j["spectrum"] = {{"frequency_unit", "1 / hexagonal_spacing"},
                         {"radial_frequency", a.spectrum.radial_frequency},
                         {"radial_power", a.spectrum.radial_power},
                         {"anisotropy_frequency", a.spectrum.anisotropy_frequency},
                         {"anisotropy_db", a.spectrum.anisotropy_db},
                         {"resolved_from", resolved_frequency(a.spectrum.params)},
                         {"peak_frequency", a.radial.peak_frequency},
                         {"peak_power", a.radial.peak_power},
                         {"low_frequency_power", a.radial.low_frequency_power},
                         {"effective_nyquist", a.radial.effective_nyquist},
                         {"oscillation", a.radial.oscillation}};
    return j;
}

void write_radial_power_csv(const Spectrum& s, std::ostream& out) {
    write_curve_csv(out, "frequency,radial_power", s.radial_frequency, s.radial_power);
}

void write_anisotropy_csv(const Spectrum& s, std::ostream& out) {
    write_curve_csv(out, "frequency,anisotropy_db", s.anisotropy_frequency, s.anisotropy_db);
}

}  // namespace ccbn
