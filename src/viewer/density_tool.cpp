#include "density_tool.h"

#include <imgui.h>

#include "panel_layout.h"
#include "file_action.h"
#include "util/errors.h"

#include <algorithm>

namespace ccbn::viewer {

void DensityTool::attach(const SurfaceMesh& mesh, std::unique_ptr<DensityEditor> editor, EditHistory* history) {
    history_ = history;
    Vec3 lo = mesh.positions.front(), hi = lo;
    for (const Vec3& p : mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    diagonal_ = std::max((hi - lo).norm(), 1e-300);
    editor_ = std::move(editor);
    sent_version_ = editor_->version();
    message_.clear();
    apply_brush_fields();
}

void DensityTool::set_brush(BrushMode mode, double radius_fraction, double strength) {
    radius_fraction_ = static_cast<float>(radius_fraction);
    set_brush_fields(mode, false, strength);
}

void DensityTool::set_brush_in_pixels(BrushMode mode, double pixels, double strength) {
    radius_pixels_ = static_cast<float>(pixels);
    set_brush_fields(mode, true, strength);
}

void DensityTool::set_brush_fields(BrushMode mode, bool in_pixels, double strength) {
    mode_ = static_cast<int>(mode);
    radius_in_pixels_ = in_pixels;
    strength_ = static_cast<float>(strength);
    apply_brush_fields();
}

void DensityTool::apply_brush_fields(double pixel_size) {
    if (!editor_) return;
    const double radius = radius_in_pixels_ ? radius_pixels_ * pixel_size : radius_fraction_ * diagonal_;
    editor_->brush = {static_cast<BrushMode>(mode_), radius, strength_};
}

void DensityTool::press(const Vec3& p, double pixel_size) {
    if (!editor_) return;
    editor_->begin_stroke();
    drag(p, pixel_size);
}

void DensityTool::drag(const Vec3& p, double pixel_size) {
    if (!editor_ || !editor_->in_stroke()) return;
    apply_brush_fields(pixel_size);
    editor_->dab(p);
}

void DensityTool::release() {
    if (!editor_) return;
    DensityEdit stroke = editor_->end_stroke();
    if (history_) history_->record(std::move(stroke));
}

void DensityTool::apply(const DensityEdit& edit, bool undo) {
    if (editor_) editor_->apply(edit, undo);
}

void DensityTool::save(const std::string& path) const {
    if (!editor_) throw OutputError(path, "no mesh open to save a density of");
    editor_->save(path);
}

void DensityTool::load(const std::string& path) {
    if (!editor_) throw InputError(path, "no mesh open to load a density onto");
    DensityEdit change = editor_->load(path);
    if (history_) history_->record(std::move(change));
}

std::shared_ptr<const SurfaceMesh> DensityTool::take_change() {
    if (!editor_ || editor_->version() == sent_version_) return nullptr;
    sent_version_ = editor_->version();
    return editor_->painted_mesh();
}

std::optional<bool> DensityTool::panel(FileBrowser& browser) {
    if (!editor_) return std::nullopt;
    section_heading("Density brush");
    bool painting = painting_;
    const bool switched = ImGui::Checkbox("paint with the left button", &painting);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The same as 'left button: paint the density' at the top. Shift+drag or the right button\n"
                          "still move the camera; a stroke is one edit for Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z)");
    static const char* kModes[] = {"raise", "lower", "smooth", "erase"};
    bool changed = ImGui::Combo("brush", &mode_, kModes, IM_ARRAYSIZE(kModes));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("raise: rho * (1 + f); lower: rho / (1 + f); smooth: towards the one-ring mean; "
                          "erase: back to the loaded density. f = strength (1 - (d/r)^2)^2");
    changed |= ImGui::Checkbox("radius in screen pixels", &radius_in_pixels_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("On: the brush keeps its size on screen as you zoom. Off: a size on the surface.");
    if (radius_in_pixels_) {
        changed |= ImGui::SliderFloat("radius", &radius_pixels_, 2.0f, 400.0f, "%.0f pixels", ImGuiSliderFlags_Logarithmic);
    } else {
        changed |= ImGui::SliderFloat("radius", &radius_fraction_, 0.002f, 0.5f, "%.3f of the diagonal",
                                      ImGuiSliderFlags_Logarithmic);
        ImGui::SameLine();
        ImGui::TextDisabled("= %.3g", radius_fraction_ * diagonal_);
    }
    changed |= ImGui::SliderFloat("strength", &strength_, 0.01f, 1.0f, "%.2f");
    if (changed) apply_brush_fields();
    ImGui::Checkbox("optimizer follows at once", &warm_);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("On: a weight phase from the current points and weights takes the new targets.\n"
                          "Off: the new density is used at the next Reset.");
    browser.path_field("density file", file_field_, sizeof file_field_, file_kinds::kDensity);
    if (ImGui::Button("Save density"))
        run_file_action("saved", file_field_, message_, [&](const std::string& path) { save(path); });
    ImGui::SameLine();
    if (ImGui::Button("Load density"))
        run_file_action("loaded", file_field_, message_, [&](const std::string& path) { load(path); });
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
    return switched ? std::optional<bool>(painting) : std::nullopt;
}

}  // namespace ccbn::viewer
