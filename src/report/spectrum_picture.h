#pragma once
// The 2D DDA spectrum as a grey-level picture (the paper's Fig. 12 insets):
// power 0 black, the white-noise level 1 mid-grey, 2.5 and above white.
#include "analysis/dda_spectrum.h"
#include "render/image.h"

namespace ccbn::report {

/// Each spectrum pixel becomes `scale` x `scale` image pixels; f = 0 at the
/// centre. An empty spectrum (fewer than two points) gives a picture that says so.
render::Image spectrum_picture(const Spectrum& spectrum, int scale = 4);

}  // namespace ccbn::report
