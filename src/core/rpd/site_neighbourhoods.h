#pragma once
// For every site, its k nearest other sites in the 4D lift and the radius
// that bounds every site left out: |lift_j - lift_i| >= radius(i) for all j
// outside the list. That radius is what certifies a triangle's clipping.
#include <limits>
#include <vector>

#include "rpd/lifted_sites.h"

namespace ccbn {

class SiteNeighbourhoods {
public:
    SiteNeighbourhoods(const LiftedSites& lifted, int k);

    const int* begin(int i) const { return indices_.data() + size_t(i) * k_; }
    int count(int i) const { return counts_[i]; }
    double radius(int i) const { return radius_[i]; }

private:
    int k_;
    std::vector<int> indices_;
    std::vector<int> counts_;
    std::vector<double> radius_;
};

}  // namespace ccbn
