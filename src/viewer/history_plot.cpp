#include "history_plot.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace ccbn::viewer {

void draw_history_plot(const HistoryPlot& plot, float height) {
    std::vector<float> shown;
    std::vector<int> steps;
    for (size_t k = 0; k < plot.values.size(); ++k) {
        const double v = plot.values[k];
        if (!std::isfinite(v) || (plot.log_scale && !(v > 0))) continue;
        shown.push_back(static_cast<float>(plot.log_scale ? std::log10(v) : v));
        steps.push_back(plot.steps[k]);
    }
    if (shown.empty()) return;
    const auto [lo, hi] = std::minmax_element(shown.begin(), shown.end());
    const float low = *lo, high = *hi > *lo ? *hi : *lo + 1;
    auto axis_value = [&](float y) { return plot.log_scale ? std::pow(10.0, double(y)) : double(y); };
    char current[64];
    std::snprintf(current, sizeof current, "%s %.3g (step %d)", plot.label, axis_value(shown.back()), steps.back());

    // The axis: its top and bottom values at the left of the curve.
    char top[32], bottom[32];
    std::snprintf(top, sizeof top, "%.2g", axis_value(high));
    std::snprintf(bottom, sizeof bottom, "%.2g", axis_value(low));
    const float axis_width = std::max(ImGui::CalcTextSize(top).x, ImGui::CalcTextSize(bottom).x) + 4;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(axis_width, 0));
    ImGui::SameLine(0, 0);
    const ImVec2 plot_min = ImGui::GetCursorScreenPos();
    const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x);
    ImGui::PushID(plot.label);
    ImGui::PlotLines("##curve", shown.data(), static_cast<int>(shown.size()), 0, current, low, high, ImVec2(width, height));
    // ImGui's own tooltip gives the index; the step is what the user needs.
    if (ImGui::IsItemHovered() && shown.size() > 1) {
        const float t = std::clamp((ImGui::GetIO().MousePos.x - plot_min.x) / width, 0.0f, 0.9999f);
        const size_t k = static_cast<size_t>(t * shown.size());
        ImGui::SetTooltip("step %d: %.4g", steps[k], axis_value(shown[k]));
    }
    ImGui::PopID();
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImU32 colour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
    list->AddText(ImVec2(origin.x, plot_min.y), colour, top);
    list->AddText(ImVec2(origin.x, plot_min.y + height - ImGui::GetTextLineHeight()), colour, bottom);
    if (plot.log_scale) list->AddText(ImVec2(origin.x, plot_min.y + height / 2 - ImGui::GetTextLineHeight() / 2), colour, "log");
}

}  // namespace ccbn::viewer
