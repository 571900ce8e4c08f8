#pragma once
// The sharp feature edges as the user draws them: edges toggled on the
// surface, filled in by dihedral angle, cleared, saved and loaded, each a
// FeatureEdit for the undo history. The curves and corners the optimizer
// holds points on are rebuilt from the edges after every change.
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "edit/edit_history.h"
#include "features/feature_curves.h"

namespace ccbn {

class FeatureEditor {
public:
    using Edge = std::pair<int, int>;  ///< mesh vertices, lower first

    FeatureEditor(std::shared_ptr<const SurfaceMesh> mesh, const FeatureCurves& initial);

    /// The side of triangle t nearest to p (a point in or near it).
    Edge nearest_edge(const Vec3& p, int t) const;
    /// Adds the edge if it is not a feature edge, else removes it.
    FeatureEdit toggle(const Edge& edge);
    /// Sets the edge as a feature edge (`on`) or not; empty if it already was.
    FeatureEdit set(const Edge& edge, bool on);
    /// Every edge whose triangles' normals differ by more than the angle, instead of the current ones.
    FeatureEdit detect(double angle_degrees);
    FeatureEdit clear();
    void apply(const FeatureEdit& edit, bool undo);

    /// "i j" per line, atomically. \throw OutputError.
    void save(const std::string& path) const;
    /// A file of "i j" lines (as `--features FILE`). \throw InputError naming it.
    FeatureEdit load(const std::string& path);

    bool has(const Edge& edge) const { return edges_.count(edge) > 0; }
    size_t edge_count() const { return edges_.size(); }
    /// The curves and corners of the current edges (null when there are none).
    std::shared_ptr<const FeatureCurves> curves() const;
    std::uint64_t version() const { return version_; }

private:
    FeatureEdit replace_with(const std::set<Edge>& edges);

    std::shared_ptr<const SurfaceMesh> mesh_;
    std::set<Edge> edges_;
    std::uint64_t version_ = 0;
    mutable std::shared_ptr<const FeatureCurves> curves_;
    mutable std::uint64_t curves_version_ = ~std::uint64_t(0);
};

}  // namespace ccbn
