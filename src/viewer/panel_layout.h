#pragma once
// The sidebar's layout: its tabs, and the headings of the sections in a
// tab. Sections are always open (no collapsing headers), so what a tab
// holds is on screen at 1280x720 without scrolling, and a test can check it.
#include <optional>
#include <string>

namespace ccbn::viewer {

enum class PanelTab { Mesh, Run, Tune, Edit, View };
constexpr int kPanelTabCount = 5;
const char* tab_title(PanelTab tab);
/// From a tab's title, any case; nullopt if no tab has it.
std::optional<PanelTab> parse_tab(const std::string& name);

/// A section's title inside a tab.
void section_heading(const char* title);
/// A line of help in the disabled colour, wrapped at the sidebar's edge.
void hint(const std::string& text);

}  // namespace ccbn::viewer
