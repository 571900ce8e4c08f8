#include "file_browser.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "file_action.h"
#include "util/errors.h"

namespace ccbn::viewer {
namespace fs = std::filesystem;
namespace {

constexpr const char* kTitle = "Choose a file";

void copy_into(char* buffer, size_t size, const std::string& text) { std::snprintf(buffer, size, "%s", text.c_str()); }

}  // namespace

FileBrowser::FileBrowser(std::string store) : last_folder_(std::move(store), 1) {}

bool FileBrowser::path_field(const char* label, char* buffer, size_t size, const FileKind& kind, const char* tip) {
    ImGui::PushID(label);
    const unsigned id = ImGui::GetID("field");
    const float button = ImGui::GetFrameHeight() * 1.6f;
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - button - ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::InputText("##path", buffer, size);
    if (tip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    const bool clicked = ImGui::Button("...", ImVec2(button, 0));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Choose the file in a dialog (%s)", kind.description);
    ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    if (tip && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImGui::PopID();
    if (clicked || requested_ == label) {
        requested_.clear();
        open(id, buffer, kind);
    }
    if (!chosen_ || target_ != id || open_) return false;
    copy_into(buffer, size, *chosen_);
    chosen_.reset();
    target_ = 0;
    return true;
}

void FileBrowser::open(unsigned target, const char* field, const FileKind& kind) {
    target_ = target;
    kind_ = kind;
    chosen_.reset();
    error_.clear();
    name_ = fs::path(field).filename().string();
    const std::string remembered = last_folder_.paths().empty() ? "" : last_folder_.paths().front();
    folder_ = starting_folder(field, remembered);
    open_ = true;
    refresh();
}

std::vector<std::string> FileBrowser::listed_extensions() const {
    return all_files_ ? std::vector<std::string>{} : kind_.extensions;
}

void FileBrowser::show_fields() {
    copy_into(folder_field_, sizeof folder_field_, folder_);
    copy_into(name_field_, sizeof name_field_, name_);
}

void FileBrowser::refresh() {
    try {
        entries_ = list_folder(folder_, listed_extensions());
        error_.clear();
    } catch (const std::exception& e) {
        entries_.clear();
        error_ = e.what();
    }
    show_fields();
}

void FileBrowser::go_to(const std::string& folder) {
    if (!fs::is_directory(folder)) throw InputError(folder, "no such folder");
    const std::string absolute = absolute_folder(folder);
    entries_ = list_folder(absolute, listed_extensions());  // throws before anything changed
    folder_ = absolute;
    error_.clear();
    show_fields();
}

void FileBrowser::pick(const std::string& name) {
    for (const FolderEntry& e : entries_) {
        if (e.name != name) continue;
        if (e.folder) go_to((fs::path(folder_) / name).string());
        else name_ = name, show_fields();
        return;
    }
    throw std::runtime_error("the dialog shows no '" + name + "' in " + folder_);
}

void FileBrowser::confirm() {
    if (name_.empty()) throw std::runtime_error("name a file, or pick one");
    const fs::path path = fs::path(folder_) / name_;
    if (fs::is_directory(path)) {
        name_.clear();
        go_to(path.string());
        return;
    }
    last_folder_.add(folder_);
    chosen_ = path.lexically_normal().string();
    open_ = false;
}

void FileBrowser::draw() {
    if (open_ && !popup_shown_) {
        ImGui::OpenPopup(kTitle);
        popup_shown_ = true;
    }
    if (!popup_shown_) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSize(ImVec2(std::min(640.0f, display.x - 40), std::min(480.0f, display.y - 40)), ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kTitle, nullptr)) {
        open_ = popup_shown_ = false;  // closed by ImGui itself
        return;
    }
    if (open_) contents();
    // Closed by OK, Cancel or Escape, or by a script between frames: the
    // popup closes from inside, where ImGui expects it.
    if (!open_) {
        ImGui::CloseCurrentPopup();
        popup_shown_ = false;
    }
    ImGui::EndPopup();
}

void FileBrowser::contents() {
    ImGui::TextDisabled("%s", kind_.description);
    if (ImGui::Button("Up")) report_errors(error_, [&] { go_to(parent_folder(folder_)); });
    ImGui::SameLine();
    if (ImGui::Button("Home") && std::getenv("HOME")) report_errors(error_, [&] { go_to(std::getenv("HOME")); });
    ImGui::SameLine();
    if (ImGui::Button("Working folder")) report_errors(error_, [&] { go_to(fs::current_path().string()); });
    ImGui::SameLine();
    if (ImGui::Checkbox("all files", &all_files_)) refresh();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##folder", folder_field_, sizeof folder_field_, ImGuiInputTextFlags_EnterReturnsTrue))
        report_errors(error_, [&] { go_to(folder_field_); });
    entry_list();
    ImGui::SetNextItemWidth(-160);
    const bool entered = ImGui::InputText("name", name_field_, sizeof name_field_, ImGuiInputTextFlags_EnterReturnsTrue);
    name_ = name_field_;
    ImGui::SameLine();
    if (ImGui::Button("OK") || entered) report_errors(error_, [&] { confirm(); });
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) cancel();
    if (!error_.empty()) ImGui::TextColored(ImVec4(0.95f, 0.3f, 0.3f, 1), "%s", error_.c_str());
}

void FileBrowser::entry_list() {
    const float below = 2 * ImGui::GetFrameHeightWithSpacing() + (error_.empty() ? 0 : ImGui::GetTextLineHeightWithSpacing());
    ImGui::BeginChild("entries", ImVec2(0, -below), true);
    std::string clicked;
    bool double_clicked = false;
    for (const FolderEntry& e : entries_) {
        const std::string shown = e.folder ? e.name + "/" : e.name;
        if (ImGui::Selectable(shown.c_str(), !e.folder && e.name == name_, ImGuiSelectableFlags_AllowDoubleClick)) {
            clicked = e.name;
            double_clicked = ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left);
        }
    }
    if (entries_.empty() && error_.empty()) ImGui::TextDisabled("(no %s here)", all_files_ ? "files" : "such files");
    ImGui::EndChild();
    if (clicked.empty()) return;
    report_errors(error_, [&] {
        pick(clicked);
        if (double_clicked && clicked == name_) confirm();
    });
}

}  // namespace ccbn::viewer
