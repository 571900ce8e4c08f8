#pragma once
// The candidate neighbours of every site: the sites whose bisectors may bound
// its power cell. Two ways to build them:
//  - lifted k nearest neighbours (fast while the weights are small next to the
//    spacing): nearest first, with a radius that bounds every site left out,
//    so the clipping can stop early and knows when to widen;
//  - CGAL's 3D regular triangulation: exactly the power neighbours, for any
//    weights, no certificate needed.
#include <limits>
#include <vector>

#include "rpd/lifted_sites.h"

namespace ccbn {

struct SiteNeighbourhoods {
    std::vector<int> offsets;  ///< neighbours of i: indices[offsets[i] .. offsets[i+1])
    std::vector<int> indices;
    std::vector<double> radius;  ///< lifted: every site left out is at least this far in 4D
    bool exact = false;          ///< true: the lists are the power neighbours themselves

    const int* begin(int i) const { return indices.data() + offsets[i]; }
    int count(int i) const { return offsets[i + 1] - offsets[i]; }
};

/// The k nearest lifted sites of each site (sorted by 4D distance).
SiteNeighbourhoods lifted_neighbourhoods(const LiftedSites& lifted, int k);

/// Power neighbours from the regular triangulation (hidden sites have none).
SiteNeighbourhoods regular_triangulation_neighbourhoods(const std::vector<Vec3>& sites,
                                                        const std::vector<double>& weights);

}  // namespace ccbn
