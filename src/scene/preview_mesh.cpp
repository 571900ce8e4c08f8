#include "scene/preview_mesh.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace ccbn::scene {
namespace {

/// The vertices grouped by the cell of a grid they lie in.
struct Clustering {
    std::vector<int> cluster_of;  ///< per mesh vertex
    int clusters = 0;
};

Clustering cluster_vertices(const SurfaceMesh& mesh, const Vec3& origin, double cell) {
    Clustering c;
    c.cluster_of.resize(mesh.positions.size());
    std::unordered_map<std::int64_t, int> by_cell;
    by_cell.reserve(mesh.positions.size() / 4);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const Vec3 i = ((mesh.positions[v] - origin) / cell).array().floor();
        // 21 bits an axis: the cell is never below 2^-20 of the box's extent.
        const std::int64_t key = (std::int64_t(i.x()) << 42) | (std::int64_t(i.y()) << 21) | std::int64_t(i.z());
        const auto [entry, inserted] = by_cell.try_emplace(key, c.clusters);
        c.cluster_of[v] = entry->second;
        c.clusters += inserted;
    }
    return c;
}

/// The triangles whose corners fall in three distinct clusters, each set of
/// three once (the first one's orientation).
std::vector<Triangle> clustered_triangles(const SurfaceMesh& mesh, const Clustering& c) {
    std::vector<std::pair<Triangle, Triangle>> kept;  // (sorted corners, corners)
    for (const Triangle& t : mesh.triangles) {
        const Triangle q{c.cluster_of[t[0]], c.cluster_of[t[1]], c.cluster_of[t[2]]};
        if (q[0] == q[1] || q[1] == q[2] || q[2] == q[0]) continue;
        Triangle sorted = q;
        std::sort(sorted.begin(), sorted.end());
        kept.push_back({sorted, q});
    }
    std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Triangle> triangles;
    for (size_t k = 0; k < kept.size(); ++k)
        if (k == 0 || kept[k].first != kept[k - 1].first) triangles.push_back(kept[k].second);
    return triangles;
}

/// Each cluster's point: the least-squares point of its vertices' triangle
/// planes (area weighted), in the directions those planes pin down, and the
/// vertices' mean in the others; the mean where that lands outside the cell's
/// reach.
std::vector<Vec3> cluster_points(const SurfaceMesh& mesh, const Clustering& c, double cell) {
    std::vector<Eigen::Matrix3d> a(c.clusters, Eigen::Matrix3d::Zero());
    std::vector<Vec3> b(c.clusters, Vec3::Zero()), sum(c.clusters, Vec3::Zero());
    std::vector<int> count(c.clusters, 0);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        sum[c.cluster_of[v]] += mesh.positions[v];
        ++count[c.cluster_of[v]];
    }
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        const Vec3 n = triangle_normal(mesh, t);
        const double area = triangle_area(mesh, t), offset = n.dot(mesh.corner(t, 0));
        for (int v : mesh.triangles[t]) {
            a[c.cluster_of[v]] += area * n * n.transpose();
            b[c.cluster_of[v]] += area * offset * n;
        }
    }
    std::vector<Vec3> points(c.clusters);
    for (int k = 0; k < c.clusters; ++k) {
        const Vec3 mean = sum[k] / count[k];
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a[k]);
        const Vec3 residual = b[k] - a[k] * mean;
        Vec3 x = mean;
        const double largest = eigen.eigenvalues().maxCoeff();
        for (int i = 0; i < 3; ++i)
            if (eigen.eigenvalues()[i] > 1e-3 * largest)
                x += eigen.eigenvectors().col(i) * (eigen.eigenvectors().col(i).dot(residual) / eigen.eigenvalues()[i]);
        points[k] = (x - mean).norm() <= std::sqrt(3.0) * cell ? x : mean;
    }
    return points;
}

}  // namespace

SurfaceMesh preview_mesh(const SurfaceMesh& mesh, int max_triangles) {
    SurfaceMesh coarse;
    Vec3 lo = Vec3::Zero(), hi = lo;
    if (!mesh.positions.empty()) lo = hi = mesh.positions[0];
    for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const double extent = (hi - lo).maxCoeff();
    if (mesh.triangle_count() <= max_triangles || !(extent > 0 && std::isfinite(extent))) {
        coarse.positions = mesh.positions;  // nothing to gain, or no grid to lay
        coarse.triangles = mesh.triangles;
        return coarse;
    }
    // A closed surface clustered on cells of side h has about 2 A / h^2
    // triangles; the guess is refined by what a pass gives.
    double cell = std::max(std::sqrt(2 * surface_area(mesh) / std::max(max_triangles, 1)), extent * 0x1p-20);
    for (;;) {
        const Clustering clustering = cluster_vertices(mesh, lo, cell);
        std::vector<Triangle> triangles = clustered_triangles(mesh, clustering);
        const int count = static_cast<int>(triangles.size());
        if (count <= max_triangles) {
            coarse.positions = cluster_points(mesh, clustering, cell);
            coarse.triangles = std::move(triangles);
            return coarse;
        }
        // Once the cell spans the box, every vertex is in one cluster: no triangle.
        cell *= std::max(1.05, std::sqrt(double(count) / max_triangles));
    }
}

}  // namespace ccbn::scene
