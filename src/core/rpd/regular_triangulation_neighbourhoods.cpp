// Power neighbours from CGAL's 3D regular triangulation (see site_neighbourhoods.h).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Spatial_lock_grid_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <limits>
#include <tbb/parallel_for.h>

#include "rpd/site_neighbourhoods.h"

namespace ccbn {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel, CGAL::Regular_triangulation_vertex_base_3<Kernel>>;
using CellBase = CGAL::Regular_triangulation_cell_base_3<Kernel>;
// Parallel insertion with TBB (CGAL locks a grid of cells over the bounding box).
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Parallel_tag>;
using RegularTriangulation =
    CGAL::Regular_triangulation_3<Kernel, Tds, CGAL::Spatial_lock_grid_3<CGAL::Tag_priority_blocking>>;
using WeightedPoint = RegularTriangulation::Weighted_point;
using BarePoint = RegularTriangulation::Bare_point;

}  // namespace

SiteNeighbourhoods regular_triangulation_neighbourhoods(const std::vector<Vec3>& sites,
                                                        const std::vector<double>& weights) {
    const int n = static_cast<int>(sites.size());
    std::vector<std::pair<WeightedPoint, int>> input;
    input.reserve(n);
    for (int i = 0; i < n; ++i)
        input.emplace_back(WeightedPoint(BarePoint(sites[i].x(), sites[i].y(), sites[i].z()), weights[i]), i);
    Vec3 lo = sites[0], hi = sites[0];
    for (const Vec3& p : sites) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    RegularTriangulation::Lock_data_structure locks(CGAL::Bbox_3(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()), 50);
    RegularTriangulation rt(input.begin(), input.end(), &locks);  // spatially sorted, parallel insertion

    SiteNeighbourhoods hoods;
    hoods.exact = true;
    hoods.radius.assign(n, std::numeric_limits<double>::infinity());
    if (rt.dimension() == 3) {
        // Every finite edge lies in a finite cell: each cell lists its other
        // three vertices under each of its four, and the per-site lists drop
        // the repeats. Cheaper than CGAL's finite edge iterator, which walks
        // around every edge to visit it once.
        std::vector<int> raw_offsets(n + 1, 0);
        for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
            for (int a = 0; a < 4; ++a) raw_offsets[c->vertex(a)->info() + 1] += 3;
        for (int i = 0; i < n; ++i) raw_offsets[i + 1] += raw_offsets[i];
        std::vector<int> raw(raw_offsets[n]);
        std::vector<int> fill(raw_offsets.begin(), raw_offsets.end() - 1);
        for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
            for (int a = 0; a < 4; ++a) {
                const int i = c->vertex(a)->info();
                for (int b = 0; b < 4; ++b)
                    if (b != a) raw[fill[i]++] = c->vertex(b)->info();
            }
        std::vector<int> counts(n, 0);
        tbb::parallel_for(tbb::blocked_range<int>(0, n, 512), [&](const tbb::blocked_range<int>& range) {
            for (int i = range.begin(); i != range.end(); ++i) {
                auto first = raw.begin() + raw_offsets[i], last = raw.begin() + raw_offsets[i + 1];
                std::sort(first, last);
                counts[i] = static_cast<int>(std::unique(first, last) - first);
            }
        });
        hoods.offsets.assign(n + 1, 0);
        for (int i = 0; i < n; ++i) hoods.offsets[i + 1] = hoods.offsets[i] + counts[i];
        hoods.indices.resize(hoods.offsets[n]);
        for (int i = 0; i < n; ++i)
            std::copy_n(raw.begin() + raw_offsets[i], counts[i], hoods.indices.begin() + hoods.offsets[i]);
        return hoods;
    }
    // Lower dimensions (coplanar or collinear sites): each finite edge once.
    std::vector<std::pair<int, int>> edges;
    for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e)
        edges.emplace_back(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info());
    hoods.offsets.assign(n + 1, 0);
    for (auto [a, b] : edges) ++hoods.offsets[a + 1], ++hoods.offsets[b + 1];
    for (int i = 0; i < n; ++i) hoods.offsets[i + 1] += hoods.offsets[i];
    hoods.indices.resize(hoods.offsets[n]);
    std::vector<int> fill(hoods.offsets.begin(), hoods.offsets.end() - 1);
    for (auto [a, b] : edges) {
        hoods.indices[fill[a]++] = b;
        hoods.indices[fill[b]++] = a;
    }
    // CGAL's spatial sort shuffles with a global random state, so the edge
    // order varies from call to call; sorted lists keep the clipping order,
    // and so the result bits, the same.
    for (int i = 0; i < n; ++i) std::sort(hoods.indices.begin() + hoods.offsets[i], hoods.indices.begin() + hoods.offsets[i + 1]);
    return hoods;
}

}  // namespace ccbn
