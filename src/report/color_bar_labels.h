#pragma once
// Numbers beside the colour bar of a rendered picture (the GL renderer draws
// the bar but no text), so saved figures carry their scale.
#include "render/image.h"
#include "render/scene.h"

namespace ccbn::report {

/// Writes the bar's low, middle and high values to its left; nothing if hidden.
void label_color_bar(render::Image& image, const render::ColorBar& bar);

}  // namespace ccbn::report
