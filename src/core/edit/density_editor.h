#pragma once
// The density as the user paints it: strokes of brush dabs on the surface,
// each ending as one edit for the undo history, and the density file saved
// and loaded. The viewer drives it from the mouse or a script; it knows
// nothing of windows.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "density/density_painter.h"
#include "edit/edit_history.h"
#include "spatial/surface_projector.h"

namespace ccbn {

class DensityEditor {
public:
    /// Paints on `mesh`'s density; erase returns to the density it has now.
    explicit DensityEditor(std::shared_ptr<const SurfaceMesh> mesh);

    DensityBrush brush;

    /// A stroke: the dabs between begin and end are one edit.
    void begin_stroke();
    /// One dab centred at the surface point closest to p (the point under
    /// the cursor); true if it changed the density. Needs a stroke begun.
    bool dab(const Vec3& p);
    /// What the stroke changed (empty if nothing, or no stroke).
    DensityEdit end_stroke();
    bool in_stroke() const { return stroke_active_; }
    /// An edit of this density taken back (undo) or done again.
    void apply(const DensityEdit& edit, bool undo);

    /// The mesh with a PLY vertex property `density` (what `ccbn density`
    /// writes), written atomically. \throw OutputError.
    void save(const std::string& path) const;
    /// A density for this mesh: a PLY mesh with the same vertices (as
    /// written by save), or a text file of one value per vertex; returns the
    /// change as an edit. \throw InputError naming the file.
    DensityEdit load(const std::string& path);

    const std::vector<double>& density() const { return density_; }
    /// The mesh with the painted density (a new copy after each change).
    std::shared_ptr<const SurfaceMesh> painted_mesh() const;
    /// Counts the changes: a caller that saw version v has seen this density if version() == v.
    std::uint64_t version() const { return version_; }

private:
    std::shared_ptr<const SurfaceMesh> mesh_;
    std::vector<double> original_, density_;
    DensityPainter painter_;
    SurfaceProjector projector_;
    bool stroke_active_ = false;
    std::vector<double> stroke_before_;
    std::uint64_t version_ = 0;
    mutable std::shared_ptr<const SurfaceMesh> painted_;  ///< of painted_version_
    mutable std::uint64_t painted_version_ = ~std::uint64_t(0);
};

}  // namespace ccbn
