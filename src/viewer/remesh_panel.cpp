#include "remesh_panel.h"

#include <chrono>
#include <imgui.h>

#include "panel_layout.h"
#include "io/triangle_mesh_writer.h"
#include "scene/preview_mesh.h"
#include "util/errors.h"
#include "util/output_files.h"

namespace ccbn::viewer {
namespace {

constexpr scene::RemeshColoring kColorings[] = {scene::RemeshColoring::Plain, scene::RemeshColoring::MinAngle,
                                                scene::RemeshColoring::Valence};
const char* kColoringNames[] = {"plain", "smallest angle", "valence"};

}  // namespace

void RemeshPanel::start(std::shared_ptr<const SurfaceMesh> mesh, const live::Snapshot& shown) {
    if (busy()) return;
    const scene::RemeshColoring coloring = kColorings[coloring_];
    job_ = std::async(std::launch::async, [mesh, points = shown.points, weights = shown.weights, targets = shown.targets,
                                           features = shown.settings.features, coloring] {
        Result result;
        result.remesh = remesh_from_points(*mesh, points, weights, targets,
                                           remesh_features(*mesh, features ? *features : FeatureCurves()));
        SurfaceMesh remeshed;
        remeshed.positions = result.remesh.positions;
        remeshed.triangles = result.remesh.triangles;
        result.preview = std::make_shared<const SurfaceMesh>(scene::preview_mesh(remeshed));
        result.scene = std::make_shared<const render::Scene>(scene::build_remesh_scene(
            result.remesh.positions, result.remesh.triangles, coloring, result.preview.get()));
        return result;
    });
    message_.clear();
}

void RemeshPanel::poll() {
    if (!busy() || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    try {
        Result result = job_.get();
        remesh_ = std::move(result.remesh);
        preview_ = std::move(result.preview);
        scene_ = std::move(result.scene);
    } catch (const std::exception& e) {
        message_ = e.what();
    }
}

void RemeshPanel::set_coloring(scene::RemeshColoring coloring) {
    for (int k = 0; k < 3; ++k)
        if (kColorings[k] == coloring) coloring_ = k;
    if (remesh_)
        scene_ = std::make_shared<const render::Scene>(
            scene::build_remesh_scene(remesh_->positions, remesh_->triangles, kColorings[coloring_], preview_.get()));
}

void RemeshPanel::save(const std::string& path) const {
    if (!remesh_) throw OutputError(path, "there is no remesh yet (Remesh first)");
    const MeshFileFormat format = mesh_format_for(path);
    write_file_atomically(path, [&](std::ostream& out) { write_triangle_mesh(out, format, remesh_->positions, remesh_->triangles); });
}

void RemeshPanel::clear() {
    remesh_.reset();
    preview_.reset();
    scene_.reset();
}

void RemeshPanel::panel(const std::shared_ptr<const SurfaceMesh>& mesh, const live::Snapshot* shown, FileBrowser& browser) {
    section_heading("Remesh");
    ImGui::BeginDisabled(busy() || !shown || !mesh);
    if (ImGui::Button(busy() ? "Remeshing..." : "Remesh the points") && shown && mesh) start(mesh, *shown);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("The restricted regular triangulation: a triangle where three cells meet, each vertex a\n"
                          "point owning its share of the surface (ccbn remesh --points). Made beside the run.");
    ImGui::Checkbox("show the remesh", &show_);
    if (ImGui::Combo("remesh colour", &coloring_, kColoringNames, IM_ARRAYSIZE(kColoringNames)))
        set_coloring(kColorings[coloring_]);
    if (remesh_) {
        const RemeshMeasures& m = remesh_->measures;
        ImGui::TextWrapped("%d vertices, %d triangles, genus %d, %d boundary loops", m.output.vertices, m.output.triangles,
                           m.output.genus, m.output.boundary_loops);
        ImGui::TextWrapped("%s; topology %s", m.output.manifold() ? "manifold" : "NOT manifold",
                           m.topology_kept() ? "as the input's" : "NOT the input's");
        ImGui::TextWrapped("angles: min %.1f, %.2f%% under 30 degrees", m.quality.min_angle, 100 * m.quality.share_below_30);
        ImGui::TextWrapped("Hausdorff %.3f%% of the diagonal; %d repairs", 100 * m.hausdorff.two_sided() / m.diagonal,
                           remesh_->repairs.total());
        browser.path_field("remesh file", path_, sizeof path_, file_kinds::kRemesh);
        if (ImGui::Button("Export remesh (.ply .off .obj)")) {
            try {
                save(path_);
                message_ = std::string("wrote ") + path_;
            } catch (const std::exception& e) {
                message_ = e.what();
            }
        }
    }
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

}  // namespace ccbn::viewer
