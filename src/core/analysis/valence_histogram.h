#pragma once
// Valences in the restricted regular triangulation (the dual of the
// restricted power diagram): the regularity measure of the paper's Fig. 9.
#include <vector>

namespace ccbn {

struct ValenceHistogram {
    std::vector<int> count;  ///< count[v]: points of valence v
    int points = 0;
    /// Share of points with valence v (0 if none).
    double share(int v) const;
    /// The paper's classes: 4 or less, 5, 6, 7, 8 or more.
    double share_at_most(int v) const;
    double share_at_least(int v) const;
};

ValenceHistogram valence_histogram(const std::vector<int>& valence);

}  // namespace ccbn
