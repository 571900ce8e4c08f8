#pragma once
// Colour maps for the heatmaps: diverging for signed errors, sequential for
// densities, the paper's valence palette, and stable random cell colours.
#include "render/scene.h"

namespace ccbn::scene {

/// t in [-1, 1]: blue (-1) through white (0) to red (+1); clamped.
render::Rgb diverging(double t);
/// t in [0, 1]: dark blue to yellow (viridis-like); clamped.
render::Rgb sequential(double t);
/// The paper's colours: 4 dark blue, 5 blue, 6 light green, 7 orange, 8+ brown; other grey.
render::Rgb valence_color(int valence);
/// A light, well separated colour per index, the same on every run.
render::Rgb random_color(int index);
/// Class k of a multi-capacity run.
render::Rgb class_color(int k);

}  // namespace ccbn::scene
