#pragma once
// What the file browser shows of a folder, read with std::filesystem (no
// GL, no ImGui: tested on its own).
#include <cstdint>
#include <string>
#include <vector>

namespace ccbn::viewer {

struct FolderEntry {
    std::string name;
    bool folder = false;
};

/// The entries of `folder` a file dialog offers: sub-folders first, then
/// the regular files whose names end in one of `extensions` (".off", any
/// case; every file if empty), each group sorted by name ignoring case.
/// Hidden entries (a leading '.') and entries that vanish or cannot be
/// examined while listing are left out.
/// \throw InputError(folder, reason) if the folder cannot be read.
std::vector<FolderEntry> list_folder(const std::string& folder, const std::vector<std::string>& extensions);

/// Where a dialog for a field holding `field` opens: the folder named in
/// that path if it exists (relative paths from the working folder), else
/// `remembered` if it is a folder, else the working folder; absolute.
std::string starting_folder(const std::string& field, const std::string& remembered);

/// `folder` made absolute (from the working folder) and normal, with no
/// trailing separator.
std::string absolute_folder(const std::string& folder);

/// The folder above `folder` (itself at the root).
std::string parent_folder(const std::string& folder);

}  // namespace ccbn::viewer
