#pragma once
// The window's file dialog. Every path field of the panels has a "..."
// button beside it (path_field) that opens one shared modal dialog on the
// field's folder, or on the folder a file was last chosen in: sub-folders
// and the files the field takes, a folder field to type into, a name field
// (for a new file to save) and OK / Cancel. The chosen path lands in the
// field; the panels' buttons (Load, Save, ...) then act on it as on a typed
// path. The last folder is kept between runs in the config folder.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "folder_listing.h"
#include "recent_files.h"

namespace ccbn::viewer {

/// What a field takes: shown in the dialog, and the extensions listed.
struct FileKind {
    const char* description;
    std::vector<std::string> extensions;  ///< empty: any file
};

/// The kinds of file the panels' fields take.
namespace file_kinds {
inline const FileKind kMesh{"meshes: .off .ply .obj .stl", {".off", ".ply", ".obj", ".stl"}};
inline const FileKind kSession{"sessions: .json", {".json"}};
inline const FileKind kDensity{"densities: the ccbn density .ply, or .txt of one value per vertex", {".ply", ".txt"}};
inline const FileKind kFeatures{"feature edges: .txt of vertex pairs", {".txt"}};
inline const FileKind kView{"views: .json", {".json"}};
inline const FileKind kPicture{"pictures: .png", {".png"}};
inline const FileKind kPoints{"point sets: .ply .xyz .csv", {".ply", ".xyz", ".csv"}};
inline const FileKind kReport{"reports: .json", {".json"}};
inline const FileKind kRemesh{"meshes: .ply .off .obj", {".ply", ".off", ".obj"}};
}  // namespace file_kinds

class FileBrowser {
public:
    /// `store`: where the last folder is kept ("" keeps it for this run only).
    explicit FileBrowser(std::string store = "");

    /// An InputText with "..." beside it, and `tip` (if any) over the text
    /// and the label. True in the frame the dialog puts a chosen path into
    /// `buffer` (of `size` bytes).
    bool path_field(const char* label, char* buffer, size_t size, const FileKind& kind, const char* tip = nullptr);
    /// The dialog, while it is open; once a frame, after every path field.
    void draw();
    bool is_open() const { return open_; }

    // What a user does in the dialog, for scripts (and the dialog itself).
    /// Opens the dialog for the field `label` when it is next drawn.
    void request(const std::string& label) { requested_ = label; }
    /// \throw InputError if `folder` cannot be listed (the dialog stays where it was).
    void go_to(const std::string& folder);
    /// As a click on an entry: a folder is entered, a file's name goes to the name field.
    /// \throw std::runtime_error if the folder shows no such entry.
    void pick(const std::string& name);
    void set_name(const std::string& name) { name_ = name; }
    /// OK: the folder and name become the field's path (a name that is a folder is entered instead).
    void confirm();
    void cancel() { open_ = false, target_ = 0; }
    const std::string& folder() const { return folder_; }

private:
    void open(unsigned target, const char* field, const FileKind& kind);
    /// The folder listed again (an unreadable one shows its error).
    void refresh();
    std::vector<std::string> listed_extensions() const;  ///< the kind's, or none with "all files"
    void show_fields();  ///< the folder and name fields from folder_ and name_
    void contents();  ///< the dialog's widgets, inside its popup
    void entry_list();

    RecentFiles last_folder_;
    bool open_ = false;
    bool popup_shown_ = false;  ///< ImGui's modal was opened for this dialog
    unsigned target_ = 0;       ///< the ImGui id of the field it fills
    std::string requested_;     ///< a field label to open for (scripts)
    FileKind kind_{"", {}};
    bool all_files_ = false;
    std::string folder_, name_, error_;
    char folder_field_[1024] = "";
    char name_field_[256] = "";
    std::vector<FolderEntry> entries_;
    std::optional<std::string> chosen_;  ///< for target_, until its field takes it
};

}  // namespace ccbn::viewer
