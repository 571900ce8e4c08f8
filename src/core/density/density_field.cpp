#include "density/density_field.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "density/local_feature_size.h"
#include "mesh/mesh_edges.h"
#include "mesh/mesh_loader.h"
#include "util/errors.h"
#include "util/parse_number.h"

namespace ccbn {
namespace {

std::vector<std::vector<int>> vertex_rings(const SurfaceMesh& mesh) {
    std::vector<std::vector<int>> ring(mesh.vertex_count());
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            ring[t[k]].push_back(t[(k + 1) % 3]);
            ring[t[k]].push_back(t[(k + 2) % 3]);
        }
    for (auto& r : ring) {
        std::sort(r.begin(), r.end());
        r.erase(std::unique(r.begin(), r.end()), r.end());
    }
    return ring;
}

std::vector<char> boundary_vertices(const SurfaceMesh& mesh) {
    std::vector<char> boundary(mesh.vertex_count(), 0);
    for (const auto& [edge, triangles] : edge_triangles(mesh))
        if (triangles.size() != 2) boundary[edge.first] = boundary[edge.second] = 1;
    return boundary;
}

double parse_ratio(const std::string& text, const std::string& whole) {
    const std::optional<double> r = parse_double(text);
    if (!r || !(*r >= 1)) throw InputError("--density", "'" + whole + "': the ratio after ':' must be a number >= 1");
    return *r;
}

}  // namespace

DensitySpec parse_density_spec(const std::string& text) {
    DensitySpec spec;
    if (text.empty()) return spec;
    const size_t colon = text.find(':');
    const std::string mode = text.substr(0, colon);
    if (mode == "uniform" && colon != std::string::npos)
        throw InputError("--density", "'" + text + "': uniform takes no ratio");
    if (mode == "uniform") spec.mode = DensityMode::Uniform;
    else if (mode == "lfs") spec.mode = DensityMode::Lfs;
    else if (mode == "curvature") spec.mode = DensityMode::Curvature;
    else {
        spec.mode = DensityMode::File;
        spec.file = text;
        return spec;
    }
    if (colon != std::string::npos) spec.ratio = parse_ratio(text.substr(colon + 1), text);
    return spec;
}

std::vector<double> squared_curvature(const SurfaceMesh& mesh) {
    const int n = mesh.vertex_count();
    std::vector<Vec3> laplacian(n, Vec3::Zero());
    std::vector<double> area(n, 0.0), angle_sum(n, 0.0);
    for (int t = 0; t < mesh.triangle_count(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const double a = triangle_area(mesh, t);
        if (a <= 0) continue;
        for (int k = 0; k < 3; ++k) {
            const int i = tri[k], j = tri[(k + 1) % 3], l = tri[(k + 2) % 3];
            const Vec3 u = mesh.positions[j] - mesh.positions[i], w = mesh.positions[l] - mesh.positions[i];
            const double cot = u.dot(w) / u.cross(w).norm();  // of the angle at i, opposite edge j-l
            laplacian[j] += cot * (mesh.positions[l] - mesh.positions[j]);
            laplacian[l] += cot * (mesh.positions[j] - mesh.positions[l]);
            angle_sum[i] += std::atan2(u.cross(w).norm(), u.dot(w));
            area[i] += a / 3;
        }
    }
    const std::vector<char> boundary = boundary_vertices(mesh);
    std::vector<double> curvature(n, NAN);
    for (int v = 0; v < n; ++v) {
        if (boundary[v] || area[v] <= 0) continue;
        const double h = laplacian[v].norm() / (4 * area[v]);  // |Delta x| = 2 |H|, Delta = (1/2A) sum cot (x_j - x_i)
        const double k = (2 * 3.14159265358979323846 - angle_sum[v]) / area[v];
        curvature[v] = std::max(0.0, 2 * h * h - k);
    }
    const auto ring = vertex_rings(mesh);
    for (int v = 0; v < n; ++v) {
        if (!std::isnan(curvature[v])) continue;
        double sum = 0;
        int count = 0;
        for (int u : ring[v])
            if (!boundary[u] && !std::isnan(curvature[u])) sum += curvature[u], ++count;
        curvature[v] = count > 0 ? sum / count : 0;
    }
    return curvature;
}

std::vector<double> bounded_density(const SurfaceMesh& mesh, std::vector<double> rho, double ratio, int passes) {
    const auto ring = vertex_rings(mesh);
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<double> smooth(rho.size());
        for (size_t v = 0; v < rho.size(); ++v) {
            double sum = rho[v];
            for (int u : ring[v]) sum += rho[u];
            smooth[v] = sum / (1 + ring[v].size());
        }
        rho.swap(smooth);
    }
    std::vector<double> sorted = rho;
    std::sort(sorted.begin(), sorted.end());
    const double top = std::max(sorted[static_cast<size_t>(0.99 * (sorted.size() - 1))], 1e-300);
    for (double& r : rho) r = std::clamp(r, top / ratio, top);
    const double mean = density_integral(mesh, rho) / surface_area(mesh);
    for (double& r : rho) r /= mean;
    return rho;
}

LoadedMesh load_mesh_with_density(const std::string& path, const DensitySpec& spec, std::string& note) {
    LoadedMesh loaded = load_mesh(path, spec.mode == DensityMode::File ? spec.file : "");
    note = spec.mode == DensityMode::File ? "" : apply_density(loaded.mesh, spec);
    return loaded;
}

std::string apply_density(SurfaceMesh& mesh, const DensitySpec& spec) {
    switch (spec.mode) {
        case DensityMode::AsLoaded: return "";
        case DensityMode::Uniform: mesh.density.assign(mesh.vertex_count(), 1.0); return "";
        case DensityMode::File: mesh.density = load_density_file(spec.file, mesh.vertex_count()); return "";
        case DensityMode::Lfs: {
            const std::vector<double> lfs = local_feature_size(mesh);
            if (std::all_of(lfs.begin(), lfs.end(), [&](double l) { return l == lfs[0]; })) {
                mesh.density.assign(mesh.vertex_count(), 1.0);
                return "the mesh lies in one plane: its local feature size is infinite everywhere, so the lfs "
                       "density is uniform";
            }
            std::vector<double> rho;
            for (double l : lfs) rho.push_back(1 / (l * l));
            mesh.density = bounded_density(mesh, rho, spec.ratio, spec.smoothing_passes);
            return "";
        }
        case DensityMode::Curvature:
            mesh.density = bounded_density(mesh, squared_curvature(mesh), spec.ratio, spec.smoothing_passes);
            return "";
    }
    return "";
}

}  // namespace ccbn
