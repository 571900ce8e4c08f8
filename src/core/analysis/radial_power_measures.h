#pragma once
// The numbers read off the radial power spectrum, in units of 1 / d_hex like
// the spectrum, all above the estimator's resolved frequency: below it the
// DDA's Gaussian window (its transform exp(-2 pi^2 sigma^2 f^2) is still above
// 1% of its peak there) turns any mismatch between the surface's and the
// plane's count of neighbours (holes, curvature) into a bump that is not the
// pattern's.
//  - the peak: the largest power, and its frequency;
//  - the low-frequency power: the mean power from there up to f = 0.5;
//  - the effective Nyquist frequency (Heck, Schloemer and Deussen 2013, as
//    Schloemer's psa reports it): the largest f up to which the power stays
//    under 0.1, the band a pattern samples without visible aliasing (the
//    resolved frequency itself if it starts above, as white noise does);
//  - the oscillation: the largest |P(f) - 1| above that frequency, the
//    strength of the ripples that show as coherent aliasing.
#include <utility>

#include "analysis/dda_spectrum.h"

namespace ccbn {

/// sqrt(ln(100) / 2) / (pi sigma): 0.32 for the default window (sigma 1.5).
double resolved_frequency(const SpectrumParams& params);

struct RadialPowerMeasures {
    double peak_frequency = 0, peak_power = 0;
    double low_frequency_power = 0;
    double effective_nyquist = 0;
    double oscillation = 0;
};

RadialPowerMeasures radial_power_measures(const Spectrum& spectrum);

}  // namespace ccbn
