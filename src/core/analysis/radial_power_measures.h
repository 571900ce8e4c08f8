#pragma once
// Two numbers the sampling literature reads off the radial power spectrum
// (Heck, Schloemer and Deussen 2013, as Schloemer's psa reports them), in
// units of 1 / d_hex like the spectrum:
//  - the effective Nyquist frequency: the largest f below which the power
//    stays under 0.1, the band a pattern samples without visible aliasing
//    (0 for white noise);
//  - the oscillation: the largest |P(f) - 1| above that frequency, the
//    strength of the ripples that show as coherent aliasing (a lattice's
//    peaks are huge, white noise's deviations small).
#include "analysis/dda_spectrum.h"

namespace ccbn {

double effective_nyquist_frequency(const Spectrum& spectrum);
double power_oscillation(const Spectrum& spectrum);

}  // namespace ccbn
