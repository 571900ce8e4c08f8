#include "analysis/valence_histogram.h"

#include <algorithm>

namespace ccbn {

ValenceHistogram valence_histogram(const std::vector<int>& valence) {
    ValenceHistogram h;
    h.points = static_cast<int>(valence.size());
    for (int v : valence) {
        if (v >= static_cast<int>(h.count.size())) h.count.resize(v + 1, 0);
        ++h.count[v];
    }
    return h;
}

double ValenceHistogram::share(int v) const {
    if (points == 0 || v < 0 || v >= static_cast<int>(count.size())) return 0;
    return static_cast<double>(count[v]) / points;
}

double ValenceHistogram::share_at_most(int v) const {
    double s = 0;
    for (int k = 0; k <= v; ++k) s += share(k);
    return s;
}

double ValenceHistogram::share_at_least(int v) const {
    double s = 0;
    for (int k = v; k < static_cast<int>(count.size()); ++k) s += share(k);
    return s;
}

}  // namespace ccbn
