#include "rpd/site_neighbourhoods.h"

#include <cmath>
#include <tbb/parallel_for.h>

namespace ccbn {

SiteNeighbourhoods::SiteNeighbourhoods(const LiftedSites& lifted, int k)
    : k_(std::max(1, std::min(k, lifted.size() - 1))) {
    const int n = lifted.size();
    indices_.assign(size_t(n) * k_, -1);
    counts_.assign(n, 0);
    radius_.assign(n, std::numeric_limits<double>::infinity());
    if (n < 2) return;
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
        std::vector<int> found;
        std::vector<double> squared;
        for (int r = range.begin(); r != range.end(); ++r) {
            const int i = lifted.spatial_order()[r];
            int got = lifted.nearest_k(lifted.lifted(i), k_ + 1, found, squared);
            int* out = indices_.data() + size_t(i) * k_;
            int kept = 0;
            for (int r = 0; r < got && kept < k_; ++r)
                if (found[r] != i) out[kept++] = found[r];
            counts_[i] = kept;
            // Everything outside the k+1 returned is at least this far; when
            // the query returned every site, nothing is left out.
            if (got == k_ + 1 && got < n) radius_[i] = std::sqrt(squared[got - 1]);
        }
    });
}

}  // namespace ccbn
