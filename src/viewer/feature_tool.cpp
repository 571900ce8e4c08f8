#include "feature_tool.h"

#include <imgui.h>

#include "panel_layout.h"
#include "file_action.h"
#include "util/errors.h"

namespace ccbn::viewer {

FeatureTool::MeshParts FeatureTool::prepare(const std::shared_ptr<const SurfaceMesh>& mesh, const FeatureCurves& initial) {
    return {std::make_unique<FeatureEditor>(mesh, initial), std::make_unique<SurfaceProjector>(*mesh)};
}

void FeatureTool::attach(std::shared_ptr<const SurfaceMesh> mesh, MeshParts parts, EditHistory* history) {
    mesh_ = std::move(mesh);
    history_ = history;
    editor_ = std::move(parts.editor);
    projector_ = std::move(parts.projector);
    sent_version_ = edited_version_ = editor_->version();
    attached_edges_ = edges();
    edited_ = false;
    stroke_adds_.reset();
    message_.clear();
}

FeatureEditor::Edge FeatureTool::edge_at(const Vec3& p) const {
    const SurfacePoint at = projector_->closest(p);
    return editor_->nearest_edge(at.position, at.triangle);
}

void FeatureTool::record(FeatureEdit edit) {
    if (history_) history_->record(std::move(edit));
}

void FeatureTool::press(const Vec3& p) {
    if (!editor_) return;
    stroke_ = {};
    stroke_adds_ = !editor_->has(edge_at(p));
    drag(p);
}

void FeatureTool::drag(const Vec3& p) {
    if (!editor_ || !stroke_adds_) return;
    const FeatureEdit edit = editor_->set(edge_at(p), *stroke_adds_);
    stroke_.added.insert(stroke_.added.end(), edit.added.begin(), edit.added.end());
    stroke_.removed.insert(stroke_.removed.end(), edit.removed.begin(), edit.removed.end());
}

void FeatureTool::release() {
    if (!stroke_adds_) return;
    stroke_adds_.reset();
    record(std::move(stroke_));
    stroke_ = {};
}

std::optional<FeatureEditor::Edge> FeatureTool::toggle_at(const Vec3& p) {
    if (!editor_) return std::nullopt;
    const FeatureEditor::Edge edge = edge_at(p);
    record(editor_->toggle(edge));
    return edge;
}

void FeatureTool::detect(double angle_degrees) {
    if (editor_) record(editor_->detect(angle_degrees));
}

void FeatureTool::clear() {
    if (editor_) record(editor_->clear());
}

void FeatureTool::apply(const FeatureEdit& edit, bool undo) {
    if (editor_) editor_->apply(edit, undo);
}

void FeatureTool::save(const std::string& path) const {
    if (!editor_) throw OutputError(path, "no mesh open to save feature edges of");
    editor_->save(path);
}

void FeatureTool::load(const std::string& path) {
    if (!editor_) throw InputError(path, "no mesh open to load feature edges onto");
    record(editor_->load(path));
}

void FeatureTool::set_edges(const std::vector<std::pair<int, int>>& edges) {
    if (!editor_) return;
    editor_->clear();
    for (const auto& e : edges) editor_->set({std::min(e.first, e.second), std::max(e.first, e.second)}, true);
}

std::vector<std::pair<int, int>> FeatureTool::edges() const {
    if (!editor_) return {};
    std::vector<std::pair<int, int>> all;
    const std::shared_ptr<const FeatureCurves> curves = editor_->curves();
    if (curves)
        for (const auto& e : curves->edges) all.emplace_back(std::min(e[0], e[1]), std::max(e[0], e[1]));
    return all;
}

bool FeatureTool::edited() const {
    if (editor_ && editor_->version() != edited_version_) {
        edited_version_ = editor_->version();
        edited_ = edges() != attached_edges_;
    }
    return edited_;
}

std::optional<std::shared_ptr<const FeatureCurves>> FeatureTool::take_change() {
    if (!editor_ || editor_->version() == sent_version_) return std::nullopt;
    sent_version_ = editor_->version();
    return editor_->curves();
}

void FeatureTool::panel(FileBrowser& browser) {
    if (!editor_) return;
    section_heading("Features");
    const std::shared_ptr<const FeatureCurves> curves = editor_->curves();
    ImGui::Text("%zu feature edges, %zu curves, %zu corners", editor_->edge_count(), curves ? curves->curves.size() : 0,
                curves ? curves->corners.size() : 0);
    ImGui::SliderFloat("angle", &angle_, 1.0f, 179.0f, "%.0f degrees");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Auto: every edge whose two triangles' normals differ by more than this angle");
    if (ImGui::Button("Auto")) detect(angle_);
    ImGui::SameLine();
    if (ImGui::Button("Clear")) clear();
    hint("'left button: toggle feature edges' draws or erases them");
    browser.path_field("feature file", file_field_, sizeof file_field_, file_kinds::kFeatures);
    if (ImGui::Button("Save features"))
        run_file_action("saved", file_field_, message_, [&](const std::string& path) { save(path); });
    ImGui::SameLine();
    if (ImGui::Button("Load features"))
        run_file_action("loaded", file_field_, message_, [&](const std::string& path) { load(path); });
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

}  // namespace ccbn::viewer
