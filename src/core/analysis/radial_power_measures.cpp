#include "analysis/radial_power_measures.h"

#include <algorithm>
#include <cmath>

namespace ccbn {

double resolved_frequency(const SpectrumParams& params) {
    return std::sqrt(std::log(100.0) / 2) / (3.14159265358979323846 * params.window_sigma);
}

RadialPowerMeasures radial_power_measures(const Spectrum& s) {
    RadialPowerMeasures m;
    const double from = resolved_frequency(s.params);
    const std::vector<double>& f = s.radial_frequency;
    const std::vector<double>& p = s.radial_power;
    size_t first = 0;
    while (first < f.size() && f[first] < from) ++first;
    if (first == f.size()) return m;
    int low = 0;
    bool in_band = true;
    m.effective_nyquist = f[first];
    for (size_t k = first; k < f.size(); ++k) {
        if (p[k] > m.peak_power) m.peak_power = p[k], m.peak_frequency = f[k];
        if (f[k] < 0.5) m.low_frequency_power += p[k], ++low;
        in_band = in_band && p[k] < 0.1;
        if (in_band) m.effective_nyquist = f[k];
    }
    if (low > 0) m.low_frequency_power /= low;
    for (size_t k = first; k < f.size(); ++k)
        if (f[k] > m.effective_nyquist) m.oscillation = std::max(m.oscillation, std::abs(p[k] - 1));
    return m;
}

}  // namespace ccbn
