#include "rpd/site_neighbourhoods.h"

#include <cmath>
#include <tbb/parallel_for.h>

namespace ccbn {

SiteNeighbourhoods lifted_neighbourhoods(const LiftedSites& lifted, int k) {
    const int n = lifted.size();
    k = std::max(1, std::min(k, n - 1));
    SiteNeighbourhoods hoods;
    hoods.indices.assign(size_t(n) * k, -1);
    hoods.radius.assign(n, std::numeric_limits<double>::infinity());
    std::vector<int> counts(n, 0);
    if (n >= 2) {
        tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
            std::vector<int> found;
            std::vector<double> squared;
            for (int r = range.begin(); r != range.end(); ++r) {
                const int i = lifted.spatial_order()[r];
                int got = lifted.nearest_k(lifted.lifted(i), k + 1, found, squared);
                int* out = hoods.indices.data() + size_t(i) * k;
                int kept = 0;
                for (int q = 0; q < got && kept < k; ++q)
                    if (found[q] != i) out[kept++] = found[q];
                counts[i] = kept;
                // Everything outside the k+1 returned is at least this far; when
                // the query returned every site, nothing is left out.
                if (got == k + 1 && got < n) hoods.radius[i] = std::sqrt(squared[got - 1]);
            }
        });
    }
    // Compact to the CSR layout (lists are full except for tiny n).
    hoods.offsets.assign(n + 1, 0);
    for (int i = 0; i < n; ++i) hoods.offsets[i + 1] = hoods.offsets[i] + counts[i];
    std::vector<int> compact(hoods.offsets[n]);
    for (int i = 0; i < n; ++i)
        std::copy_n(hoods.indices.begin() + size_t(i) * k, counts[i], compact.begin() + hoods.offsets[i]);
    hoods.indices = std::move(compact);
    return hoods;
}

}  // namespace ccbn
