#include "edit/density_editor.h"

#include "io/mesh_ply_writer.h"
#include "mesh/mesh_loader.h"
#include "util/errors.h"
#include "util/output_files.h"

namespace ccbn {

DensityEditor::DensityEditor(std::shared_ptr<const SurfaceMesh> mesh)
    : mesh_(std::move(mesh)), original_(mesh_->density), density_(original_), painter_(*mesh_), projector_(*mesh_) {}

void DensityEditor::begin_stroke() {
    stroke_active_ = true;
    stroke_before_ = density_;
}

bool DensityEditor::dab(const Vec3& p) {
    if (!stroke_active_) return false;
    const SurfacePoint at = projector_.closest(p);
    const bool changed = !painter_.paint(brush, at.position, at.triangle, original_, density_).empty();
    if (changed) ++version_;
    return changed;
}

DensityEdit DensityEditor::end_stroke() {
    if (!stroke_active_) return {};
    stroke_active_ = false;
    DensityEdit edit = DensityEdit::between(stroke_before_, density_);
    stroke_before_.clear();
    return edit;
}

void DensityEditor::apply(const DensityEdit& edit, bool undo) {
    edit.apply(density_, undo);
    ++version_;
}

void DensityEditor::save(const std::string& path) const {
    OutputFiles outputs;
    outputs.add(path, "density file");
    const std::shared_ptr<const SurfaceMesh> mesh = painted_mesh();
    outputs.write(path, [&](std::ostream& out) { write_mesh_with_density(*mesh, out); });
    outputs.commit();
}

DensityEdit DensityEditor::load(const std::string& path) {
    std::vector<double> loaded;
    const bool ply = path.size() >= 4 && path.compare(path.size() - 4, 4, ".ply") == 0;
    if (ply) {
        const LoadedMesh other = load_mesh(path);
        if (other.mesh.vertex_count() != mesh_->vertex_count() || other.mesh.positions != mesh_->positions)
            throw InputError(path, "its mesh is not this one (" + std::to_string(other.mesh.vertex_count()) +
                                       " vertices against " + std::to_string(mesh_->vertex_count()) +
                                       ", or at other places): a density file holds the mesh it was painted on");
        loaded = other.mesh.density;
    } else {
        loaded = load_density_file(path, mesh_->vertex_count());
    }
    DensityEdit edit = DensityEdit::between(density_, loaded);
    density_ = std::move(loaded);
    ++version_;
    return edit;
}

std::shared_ptr<const SurfaceMesh> DensityEditor::painted_mesh() const {
    if (painted_version_ != version_) {
        auto mesh = std::make_shared<SurfaceMesh>(*mesh_);
        mesh->density = density_;
        painted_ = std::move(mesh);
        painted_version_ = version_;
    }
    return painted_;
}

}  // namespace ccbn
