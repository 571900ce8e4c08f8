#include "panel_layout.h"

#include <imgui.h>

#include "util/lowercase.h"

namespace ccbn::viewer {

const char* tab_title(PanelTab tab) {
    switch (tab) {
        case PanelTab::Mesh: return "Mesh";
        case PanelTab::Run: return "Run";
        case PanelTab::Tune: return "Tune";
        case PanelTab::Edit: return "Edit";
        case PanelTab::View: return "View";
    }
    return "?";
}

std::optional<PanelTab> parse_tab(const std::string& name) {
    for (int k = 0; k < kPanelTabCount; ++k)
        if (lowercase(name) == lowercase(tab_title(static_cast<PanelTab>(k)))) return static_cast<PanelTab>(k);
    return std::nullopt;
}

void section_heading(const char* title) {
    ImGui::Spacing();
    ImGui::TextColored(ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive), "%s", title);
    ImGui::Separator();
}

void hint(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

}  // namespace ccbn::viewer
