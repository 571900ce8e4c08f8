#include "edit/feature_editor.h"

#include <algorithm>
#include <limits>

#include "util/output_files.h"

namespace ccbn {
namespace {

using Edge = FeatureEditor::Edge;

Edge ordered(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

std::set<Edge> edges_of(const FeatureCurves& curves) {
    std::set<Edge> edges;
    for (const auto& e : curves.edges) edges.insert(ordered(e[0], e[1]));
    return edges;
}

}  // namespace

FeatureEditor::FeatureEditor(std::shared_ptr<const SurfaceMesh> mesh, const FeatureCurves& initial)
    : mesh_(std::move(mesh)), edges_(edges_of(initial)) {}

Edge FeatureEditor::nearest_edge(const Vec3& p, int t) const {
    const Triangle& tri = mesh_->triangles[t];
    Edge best = ordered(tri[0], tri[1]);
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const int a = tri[k], b = tri[(k + 1) % 3];
        const double d = distance_to_segment(p, mesh_->positions[a], mesh_->positions[b]);
        if (d < nearest) nearest = d, best = ordered(a, b);
    }
    return best;
}

FeatureEdit FeatureEditor::toggle(const Edge& edge) { return set(edge, !has(edge)); }

FeatureEdit FeatureEditor::set(const Edge& edge, bool on) {
    FeatureEdit edit;
    if (on == has(edge)) return edit;
    (on ? edit.added : edit.removed).push_back(edge);
    apply(edit, false);
    return edit;
}

FeatureEdit FeatureEditor::replace_with(const std::set<Edge>& edges) {
    FeatureEdit edit;
    std::set_difference(edges.begin(), edges.end(), edges_.begin(), edges_.end(), std::back_inserter(edit.added));
    std::set_difference(edges_.begin(), edges_.end(), edges.begin(), edges.end(), std::back_inserter(edit.removed));
    if (!edit.empty()) apply(edit, false);
    return edit;
}

FeatureEdit FeatureEditor::detect(double angle_degrees) {
    return replace_with(edges_of(detect_feature_curves(*mesh_, angle_degrees)));
}

FeatureEdit FeatureEditor::clear() { return replace_with({}); }

void FeatureEditor::apply(const FeatureEdit& edit, bool undo) {
    for (const Edge& e : undo ? edit.added : edit.removed) edges_.erase(e);
    for (const Edge& e : undo ? edit.removed : edit.added) edges_.insert(e);
    ++version_;
}

void FeatureEditor::save(const std::string& path) const {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "# ccbn feature edges: two mesh vertex indices per line\n";
        for (const Edge& e : edges_) out << e.first << ' ' << e.second << '\n';
    });
}

FeatureEdit FeatureEditor::load(const std::string& path) { return replace_with(edges_of(read_feature_curves(*mesh_, path))); }

std::shared_ptr<const FeatureCurves> FeatureEditor::curves() const {
    if (curves_version_ != version_) {
        curves_version_ = version_;
        if (edges_.empty()) {
            curves_ = nullptr;
        } else {
            const std::vector<std::pair<int, int>> pairs(edges_.begin(), edges_.end());
            curves_ = std::make_shared<const FeatureCurves>(
                feature_curves_from_edges(*mesh_, pairs, "features", [](size_t) { return std::string(); }));
        }
    }
    return curves_;
}

}  // namespace ccbn
