#pragma once
// What the renderer draws: plain, immutable geometry with colours. It knows
// nothing of where the data came from (optimizer, file, test): the scene
// builder in src/scene turns core results into one of these.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace ccbn::render {

using Float3 = std::array<float, 3>;
using Rgb = std::array<float, 3>;

/// Indexed triangles with per-vertex normals and colours (the shaded
/// surface, or the cell pieces). Shared vertices keep software renderers fast.
struct TriangleMesh {
    std::vector<Float3> positions;
    std::vector<Float3> normals;
    std::vector<Rgb> colors;
    std::vector<std::uint32_t> indices;  ///< three per triangle
};

/// Where the lines (cells, mesh edges) or points of a layer lie a few pixels
/// apart on screen, one pixel each would cover the surface: at a million
/// cells the whole picture is the boundary colour. The renderer fades such
/// a layer where its `spacing`, the typical distance between neighbouring
/// lines or points in world units, projects to under kFadeFullPixels
/// (0: never faded, as feature curves are not).
constexpr float kFadeFullPixels = 8, kFadeGonePixels = 2;

struct LineSet {
    std::vector<Float3> endpoints;  ///< two per segment
    float spacing = 0;              ///< see kFadeFullPixels
};

struct PointCloud {
    std::vector<Float3> positions;
    std::vector<Rgb> colors;
    float spacing = 0;  ///< see kFadeFullPixels
};

/// A colour legend for the view: a ramp from `low` to `high`.
struct ColorBar {
    bool visible = false;
    std::vector<Rgb> ramp;  ///< evenly spaced samples from low to high
    double low = 0, high = 0;
    bool log_scale = false;  ///< the ramp is even in log(value)
};

/// Where the renderer draws the bar, in normalized device coordinates.
constexpr float kColorBarLeft = 0.88f, kColorBarRight = 0.94f, kColorBarBottom = -0.7f, kColorBarTop = 0.7f;

/// A number no scene of this process had before.
inline std::uint64_t new_scene_version() {
    static std::atomic<std::uint64_t> next{1};
    return next++;
}

struct Scene {
    TriangleMesh surface;
    /// The bare mesh, plainly shaded: drawn whole, in one frame, while the
    /// camera moves over a scene too large to draw in one (empty: none).
    TriangleMesh preview;
    LineSet cell_boundaries;
    LineSet wireframe;
    LineSet feature_curves;  ///< the sharp feature edges the points are held on
    PointCloud points;
    ColorBar color_bar;
    Float3 bounds_min{0, 0, 0}, bounds_max{0, 0, 0};
    /// Each scene built in this process has its own (a copy keeps it): the
    /// renderer and the view cache tell by it whether a scene is on the GPU
    /// or drawn already. Two runs of the optimizer, or two remeshes, each
    /// counting from 1, would otherwise pass for each other.
    std::uint64_t version = new_scene_version();
};

using SceneHandle = std::shared_ptr<const Scene>;

}  // namespace ccbn::render
