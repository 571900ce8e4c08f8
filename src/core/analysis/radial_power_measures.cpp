#include "analysis/radial_power_measures.h"

#include <algorithm>
#include <cmath>

namespace ccbn {

double effective_nyquist_frequency(const Spectrum& s) {
    double nyquist = 0;
    for (size_t k = 0; k < s.radial_power.size() && s.radial_power[k] < 0.1; ++k) nyquist = s.radial_frequency[k];
    return nyquist;
}

double power_oscillation(const Spectrum& s) {
    const double nyquist = effective_nyquist_frequency(s);
    double oscillation = 0;
    for (size_t k = 0; k < s.radial_power.size(); ++k)
        if (s.radial_frequency[k] > nyquist) oscillation = std::max(oscillation, std::abs(s.radial_power[k] - 1));
    return oscillation;
}

}  // namespace ccbn
