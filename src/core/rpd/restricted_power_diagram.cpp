#include "rpd/restricted_power_diagram.h"

#include <algorithm>
#include <numeric>
#include <optional>
#include <tbb/parallel_for.h>

#include "rpd/lifted_sites.h"
#include "rpd/site_neighbourhoods.h"
#include "rpd/triangle_clipper.h"
#include "spatial/morton_order.h"
#include "util/stopwatch.h"

namespace ccbn {
namespace {

// Fixed batch boundaries make the summation order, and so the result bits,
// independent of the number of threads.
constexpr int kTrianglesPerBatch = 256;

/// The identity when `order` does not fit `count` items.
const std::vector<int>& order_or_identity(const std::vector<int>& order, int count, std::vector<int>& identity) {
    if (static_cast<int>(order.size()) == count) return order;
    identity.resize(count);
    std::iota(identity.begin(), identity.end(), 0);
    return identity;
}

// Vertices in spatial order, each search starting from the previous one's
// owner, which is usually the answer or next to it.
std::vector<int> vertex_owners(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const PowerTree& tree) {
    std::vector<int> owner(positions.size()), identity;
    const std::vector<int>& order = order_or_identity(mesh.vertex_order, mesh.vertex_count(), identity);
    tbb::parallel_for(tbb::blocked_range<int>(0, mesh.vertex_count(), 512), [&](const tbb::blocked_range<int>& r) {
        std::vector<std::pair<double, int>> stack;
        int guess = -1;
        for (int k = r.begin(); k != r.end(); ++k) {
            const int v = order[k];
            guess = owner[v] = tree.nearest(positions[v], guess, stack);
        }
    });
    return owner;
}

// The power tree with candidates per group of triangles is exact for any
// weights and was the fastest measured (bunny, 2 threads, random sites with
// random small weights: 41 ms at 10K sites against 47-49 ms for the lifted
// k-NN; 240 ms at 100K against 270 ms), and it needs no certificate, so it
// does not slow down when the weights spread over hundreds of cell areas
// on the first Newton steps, where the lifted neighbourhoods stop certifying
// and the regular triangulation took 100 ms at 10K.
NeighbourSearch resolved_search(NeighbourSearch search) {
    return search == NeighbourSearch::Auto ? NeighbourSearch::PowerTree : search;
}

std::vector<TriangleBatch> clip_all_triangles(const ClipContext& context) {
    const int triangles = context.mesh.triangle_count();
    const int batches = (triangles + kTrianglesPerBatch - 1) / kTrianglesPerBatch;
    std::vector<TriangleBatch> results(batches);
    std::vector<int> identity;
    const std::vector<int>* order = &order_or_identity(context.mesh.triangle_order, triangles, identity);
    tbb::parallel_for(tbb::blocked_range<int>(0, batches, 1), [&](const tbb::blocked_range<int>& r) {
        TriangleClipper clipper(context);
        for (int b = r.begin(); b != r.end(); ++b) {
            const int first = b * kTrianglesPerBatch, end = std::min(triangles, first + kTrianglesPerBatch);
            clipper.clip_run(order->data() + first, end - first, results[b]);
        }
    });
    return results;
}

void sum_cells(const std::vector<TriangleBatch>& batches, RestrictedPowerDiagram& rpd) {
    for (const TriangleBatch& batch : batches) {
        rpd.certificate_fallbacks += batch.fallbacks;
        for (const PieceRecord& piece : batch.pieces) {
            rpd.capacity[piece.site] += piece.mass;
            rpd.first_moment[piece.site] += piece.first_moment;
            rpd.energy[piece.site] += piece.energy;
        }
    }
}

void sum_neighbours(const std::vector<TriangleBatch>& batches, RestrictedPowerDiagram& rpd) {
    // Records grouped by i in batch order (CSR) right in rpd.neighbours, then
    // per site in parallel: a stable sort by j keeps each pair's summation
    // order, and so the bits, independent of the thread count. At a million
    // sites the records take 300 MB, so they are merged in place.
    const int n = rpd.site_count();
    std::vector<int> offset(n + 1, 0);
    for (const TriangleBatch& batch : batches)
        for (const HessianRecord& h : batch.hessian) ++offset[h.i + 1];
    for (int i = 0; i < n; ++i) offset[i + 1] += offset[i];
    std::vector<NeighbourPair>& grouped = rpd.neighbours;
    grouped.resize(offset[n]);
    {
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        for (const TriangleBatch& batch : batches)
            for (const HessianRecord& h : batch.hessian) grouped[fill[h.i]++] = {h.i, h.j, h.hessian, h.bisector_moment};
    }
    std::vector<int> distinct(n, 0);
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 512), [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i != r.end(); ++i) {
            auto first = grouped.begin() + offset[i], last = grouped.begin() + offset[i + 1];
            // Insertion sort: stable, allocation-free (std::stable_sort takes a
            // heap buffer on every call), and the lists are short.
            for (auto it = first; it != last; ++it)
                for (auto k = it; k != first && (k - 1)->j > k->j; --k) std::iter_swap(k - 1, k);
            auto out = first;
            for (auto it = first; it != last; ++it) {
                if (out != first && (out - 1)->j == it->j) {
                    (out - 1)->hessian += it->hessian;
                    (out - 1)->bisector_moment += it->bisector_moment;
                } else {
                    *out++ = *it;
                }
            }
            distinct[i] = static_cast<int>(out - first);
        }
    });
    // Each site's merged pairs move down to their final place, in order.
    size_t end = 0;
    for (int i = 0; i < n; ++i) {
        if (end != static_cast<size_t>(offset[i]))
            std::move(grouped.begin() + offset[i], grouped.begin() + offset[i] + distinct[i], grouped.begin() + end);
        end += distinct[i];
    }
    grouped.resize(end);
    for (const NeighbourPair& p : rpd.neighbours) ++rpd.valence[p.i], ++rpd.valence[p.j];
}

void gather_geometry(const std::vector<TriangleBatch>& batches, RestrictedPowerDiagram& rpd) {
    for (const TriangleBatch& batch : batches) {
        const int offset = static_cast<int>(rpd.piece_points.size());
        for (size_t p = 0; p < batch.pieces.size(); ++p) {
            const PieceRecord& piece = batch.pieces[p];
            rpd.pieces.push_back({piece.site, batch.piece_triangle[p], offset + piece.first_point, piece.point_count});
        }
        rpd.piece_points.insert(rpd.piece_points.end(), batch.points.begin(), batch.points.end());
        rpd.piece_edge_labels.insert(rpd.piece_edge_labels.end(), batch.labels.begin(), batch.labels.end());
    }
}

}  // namespace

double RestrictedPowerDiagram::total_capacity() const {
    double sum = 0;
    for (double m : capacity) sum += m;
    return sum;
}

int RestrictedPowerDiagram::empty_cells() const {
    return static_cast<int>(std::count_if(capacity.begin(), capacity.end(), [](double m) { return m <= 0; }));
}

Vec3 RestrictedPowerDiagram::barycenter(int i, const Vec3& site) const {
    return capacity[i] > 0 ? Vec3(first_moment[i] / capacity[i]) : site;
}

namespace {

/// The diagram of sites stored in a spatially coherent order; `positions`
/// are the mesh's vertices in the sites' frame.
RestrictedPowerDiagram compute_in_order(const SurfaceMesh& mesh, const std::vector<Vec3>& positions,
                                        const std::vector<Vec3>& sites, const std::vector<double>& weights,
                                        const RpdOptions& options) {
    const int n = static_cast<int>(sites.size());
    RestrictedPowerDiagram rpd;
    rpd.capacity.assign(n, 0.0);
    rpd.first_moment.assign(n, Vec3::Zero());
    rpd.energy.assign(n, 0.0);
    rpd.valence.assign(n, 0);
    if (n == 0) return rpd;

    auto start = Clock::now();
    rpd.search = resolved_search(options.search);
    const PowerTree tree(sites, weights);  // the vertex owners, in every search
    std::optional<LiftedSites> lifted;
    SiteNeighbourhoods neighbourhoods;
    if (rpd.search == NeighbourSearch::LiftedKnn) {
        lifted.emplace(sites, weights);
        neighbourhoods = lifted_neighbourhoods(*lifted, options.site_neighbours);
    } else if (rpd.search == NeighbourSearch::RegularTriangulation) {
        neighbourhoods = regular_triangulation_neighbourhoods(sites, weights);
    }
    const std::vector<int> owner = vertex_owners(mesh, positions, tree);
    rpd.timings.neighbourhoods = seconds_since(start);

    start = Clock::now();
    ClipContext context{mesh,
                        positions,
                        sites,
                        weights,
                        lifted ? &*lifted : nullptr,
                        neighbourhoods,
                        owner,
                        options.keep_geometry,
                        1e-12 * bounding_diagonal(mesh),
                        rpd.search == NeighbourSearch::PowerTree ? &tree : nullptr};
    std::vector<TriangleBatch> batches = clip_all_triangles(context);
    rpd.timings.clipping = seconds_since(start);

    start = Clock::now();
    sum_cells(batches, rpd);
    sum_neighbours(batches, rpd);
    if (options.keep_geometry) gather_geometry(batches, rpd);
    rpd.timings.reduction = seconds_since(start);
    return rpd;
}

/// Where the diagram is computed: at the mesh's centre when the mesh lies
/// far from the origin for its size. Clipped points are rounded to the
/// spacing of doubles at their coordinates; a unit mesh at 1e7 would lose
/// 1e-9 of its extent there, and its cells 1e-8 of their area.
Vec3 diagram_origin(const SurfaceMesh& mesh) {
    if (mesh.positions.empty()) return Vec3::Zero();
    Vec3 lo = mesh.positions[0], hi = lo;
    for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Vec3 centre = 0.5 * (lo + hi);
    return centre.norm() > (hi - lo).norm() ? centre : Vec3::Zero();
}

/// Results of a diagram computed around `origin`, in the caller's frame.
void move_to_frame(RestrictedPowerDiagram& rpd, const Vec3& origin) {
    for (size_t i = 0; i < rpd.capacity.size(); ++i) rpd.first_moment[i] += rpd.capacity[i] * origin;
    for (NeighbourPair& p : rpd.neighbours) p.bisector_moment += p.hessian * origin;
    for (Vec3& p : rpd.piece_points) p += origin;
}

}  // namespace

// Every phase looks sites up by index: the kd-trees, the clipping (sites,
// weights, lifts of the neighbours) and the per-site sums. In input order,
// which is random for sampled points, those lookups miss the cache; so the
// diagram is computed on the sites sorted along a Morton curve and its
// results are put back in input order.
RestrictedPowerDiagram compute_restricted_power_diagram(const SurfaceMesh& mesh, const std::vector<Vec3>& sites,
                                                        const std::vector<double>& weights,
                                                        const RpdOptions& options) {
    const auto start = Clock::now();
    const std::vector<int> order = morton_order(sites);  // order[k]: input index of sorted site k
    const int n = static_cast<int>(sites.size());
    const Vec3 origin = diagram_origin(mesh);
    std::vector<Vec3> sorted_sites(n);
    std::vector<double> sorted_weights(n);
    for (int k = 0; k < n; ++k) sorted_sites[k] = sites[order[k]] - origin, sorted_weights[k] = weights[order[k]];
    std::vector<Vec3> local_positions;
    if (origin != Vec3::Zero()) {
        local_positions.resize(mesh.positions.size());
        for (size_t v = 0; v < local_positions.size(); ++v) local_positions[v] = mesh.positions[v] - origin;
    }
    const double sorting = seconds_since(start);

    RestrictedPowerDiagram sorted = compute_in_order(
        mesh, origin != Vec3::Zero() ? local_positions : mesh.positions, sorted_sites, sorted_weights, options);
    move_to_frame(sorted, origin);

    const auto restore = Clock::now();
    RestrictedPowerDiagram rpd;
    rpd.capacity.resize(n);
    rpd.first_moment.resize(n);
    rpd.energy.resize(n);
    rpd.valence.resize(n);
    for (int k = 0; k < n; ++k) {
        rpd.capacity[order[k]] = sorted.capacity[k];
        rpd.first_moment[order[k]] = sorted.first_moment[k];
        rpd.energy[order[k]] = sorted.energy[k];
        rpd.valence[order[k]] = sorted.valence[k];
    }
    rpd.neighbours = std::move(sorted.neighbours);
    for (NeighbourPair& p : rpd.neighbours) {
        p.i = order[p.i], p.j = order[p.j];
        if (p.i > p.j) std::swap(p.i, p.j);
    }
    rpd.pieces = std::move(sorted.pieces);
    for (CellPiece& piece : rpd.pieces) piece.site = order[piece.site];
    rpd.piece_points = std::move(sorted.piece_points);
    rpd.piece_edge_labels = std::move(sorted.piece_edge_labels);
    for (int& label : rpd.piece_edge_labels)
        if (label >= 0) label = order[label];
    rpd.timings = sorted.timings;
    rpd.timings.neighbourhoods += sorting;
    rpd.timings.reduction += seconds_since(restore);
    rpd.certificate_fallbacks = sorted.certificate_fallbacks;
    rpd.search = sorted.search;
    return rpd;
}

}  // namespace ccbn
