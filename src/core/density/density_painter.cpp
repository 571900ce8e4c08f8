#include "density/density_painter.h"

#include <algorithm>

#include "util/errors.h"

namespace ccbn {

BrushMode parse_brush_mode(const std::string& word) {
    if (word == "raise") return BrushMode::Raise;
    if (word == "lower") return BrushMode::Lower;
    if (word == "smooth") return BrushMode::Smooth;
    if (word == "erase") return BrushMode::Erase;
    throw InputError("brush", "unknown brush mode '" + word + "' (raise, lower, smooth or erase)");
}

const char* to_string(BrushMode mode) {
    switch (mode) {
        case BrushMode::Raise: return "raise";
        case BrushMode::Lower: return "lower";
        case BrushMode::Smooth: return "smooth";
        case BrushMode::Erase: return "erase";
    }
    return "raise";
}

DensityPainter::DensityPainter(const SurfaceMesh& mesh) : mesh_(mesh), seen_(mesh.vertex_count(), 0) {
    // Each triangle side is listed from both ends, once per triangle; the
    // duplicates (two triangles per interior edge) are removed per vertex.
    const int n = mesh.vertex_count();
    std::vector<std::vector<int>> rings(n);
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) rings[t[k]].push_back(t[(k + 1) % 3]), rings[t[(k + 1) % 3]].push_back(t[k]);
    neighbour_offset_.assign(n + 1, 0);
    for (int v = 0; v < n; ++v) {
        std::sort(rings[v].begin(), rings[v].end());
        rings[v].erase(std::unique(rings[v].begin(), rings[v].end()), rings[v].end());
        neighbour_offset_[v + 1] = neighbour_offset_[v] + static_cast<int>(rings[v].size());
    }
    neighbours_.reserve(neighbour_offset_[n]);
    for (const std::vector<int>& ring : rings) neighbours_.insert(neighbours_.end(), ring.begin(), ring.end());
}

void DensityPainter::reach(const Vec3& centre, int face, double radius) {
    reached_.clear();
    distance_.clear();
    auto visit = [&](int v) {
        if (seen_[v]) return;
        seen_[v] = 1;
        const double d = (mesh_.positions[v] - centre).norm();
        if (d >= radius) return;
        reached_.push_back(v);
        distance_.push_back(d);
    };
    for (int k = 0; k < 3; ++k) visit(mesh_.triangles[face][k]);
    std::vector<int> checked;  // every vertex seen, reached or not, to clear seen_
    for (size_t next = 0; next < reached_.size(); ++next)
        for (int k = neighbour_offset_[reached_[next]]; k < neighbour_offset_[reached_[next] + 1]; ++k) {
            if (!seen_[neighbours_[k]]) checked.push_back(neighbours_[k]);
            visit(neighbours_[k]);
        }
    for (int k = 0; k < 3; ++k) seen_[mesh_.triangles[face][k]] = 0;
    for (int v : checked) seen_[v] = 0;
}

double DensityPainter::one_ring_mean(int v, const std::vector<double>& density) const {
    const int begin = neighbour_offset_[v], end = neighbour_offset_[v + 1];
    if (begin == end) return density[v];
    double sum = 0;
    for (int k = begin; k < end; ++k) sum += density[neighbours_[k]];
    return sum / (end - begin);
}

std::vector<int> DensityPainter::paint(const DensityBrush& brush, const Vec3& centre, int face,
                                       const std::vector<double>& original, std::vector<double>& density) {
    if (face < 0 || face >= mesh_.triangle_count() || !(brush.radius > 0) || !(brush.strength > 0)) return {};
    reach(centre, face, brush.radius);
    const double strength = std::min(brush.strength, 1.0);
    // Smoothing reads the one-rings before any of them changes, so the
    // result does not depend on the order the vertices were reached in.
    std::vector<double> updated(reached_.size());
    for (size_t k = 0; k < reached_.size(); ++k) {
        const int v = reached_[k];
        const double s = 1 - (distance_[k] / brush.radius) * (distance_[k] / brush.radius);
        const double f = strength * s * s;
        switch (brush.mode) {
            case BrushMode::Raise: updated[k] = density[v] * (1 + f); break;
            case BrushMode::Lower: updated[k] = density[v] / (1 + f); break;
            case BrushMode::Smooth: updated[k] = density[v] + f * (one_ring_mean(v, density) - density[v]); break;
            case BrushMode::Erase: updated[k] = density[v] + f * (original[v] - density[v]); break;
        }
    }
    std::vector<int> changed;
    for (size_t k = 0; k < reached_.size(); ++k)
        if (updated[k] != density[reached_[k]]) density[reached_[k]] = updated[k], changed.push_back(reached_[k]);
    return changed;
}

}  // namespace ccbn
