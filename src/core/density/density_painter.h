#pragma once
// Paints the per-vertex density with a round brush on the surface, as the
// viewer's density tool does under the cursor.
//
// A dab reaches the vertices within the brush radius of its centre that are
// connected to the centre's triangle through such vertices: a sheet that
// passes close by, but is not joined to the painted one within the radius,
// keeps its density. Each reached vertex at distance d gets the falloff
// f = strength (1 - (d/r)^2)^2, and
//  - raise:  rho <- rho (1 + f)    (lower undoes raise exactly in real numbers)
//  - lower:  rho <- rho / (1 + f)
//  - smooth: rho <- rho + f (mean of the one-ring - rho)
//  - erase:  rho <- rho + f (original - rho), back towards the loaded density;
// each keeps a positive density positive.
#include <string>
#include <vector>

#include "mesh/surface_mesh.h"

namespace ccbn {

enum class BrushMode { Raise, Lower, Smooth, Erase };

/// "raise", "lower", "smooth", "erase"; \throw InputError otherwise.
BrushMode parse_brush_mode(const std::string& word);
const char* to_string(BrushMode mode);

struct DensityBrush {
    BrushMode mode = BrushMode::Raise;
    double radius = 0.1;   ///< in the mesh's units
    double strength = 0.5; ///< in [0, 1]: the falloff at the centre
};

class DensityPainter {
public:
    explicit DensityPainter(const SurfaceMesh& mesh);

    /// One dab at `centre`, a point of triangle `face`, into `density`
    /// (`original` is what erase returns to). Returns the vertices it changed.
    std::vector<int> paint(const DensityBrush& brush, const Vec3& centre, int face, const std::vector<double>& original,
                           std::vector<double>& density);

private:
    /// The vertices within the radius reached from the face's corners, with
    /// their distances (into reached_, distance_).
    void reach(const Vec3& centre, int face, double radius);
    double one_ring_mean(int v, const std::vector<double>& density) const;

    const SurfaceMesh& mesh_;
    std::vector<int> neighbour_offset_, neighbours_;  ///< the one-rings, by vertex (CSR)
    std::vector<int> reached_;
    std::vector<double> distance_;
    std::vector<char> seen_;
};

}  // namespace ccbn
