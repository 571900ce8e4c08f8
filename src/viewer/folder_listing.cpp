#include "folder_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "util/errors.h"
#include "util/lowercase.h"

namespace ccbn::viewer {
namespace fs = std::filesystem;
namespace {

bool has_extension(const std::string& name, const std::vector<std::string>& extensions) {
    if (extensions.empty()) return true;
    const std::string lower = lowercase(name);
    return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& e) {
        const std::string ending = lowercase(e);
        return lower.size() > ending.size() && lower.compare(lower.size() - ending.size(), ending.size(), ending) == 0;
    });
}

bool is_folder(const fs::path& path) {
    std::error_code error;
    return !path.empty() && fs::is_directory(path, error);
}

}  // namespace

std::string absolute_folder(const std::string& folder) {
    const fs::path path(folder);
    std::error_code error;
    const fs::path absolute = fs::absolute(path, error);
    const fs::path normal = (error ? path : absolute).lexically_normal();
    // "/a/b/." normalizes to "/a/b/": the folder is "/a/b".
    return (normal.has_filename() || normal == normal.root_path() ? normal : normal.parent_path()).string();
}

std::vector<FolderEntry> list_folder(const std::string& folder, const std::vector<std::string>& extensions) {
    std::error_code error;
    fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, error);
    if (error) throw InputError(folder, error.message());
    std::vector<FolderEntry> entries;
    for (; it != fs::directory_iterator(); it.increment(error)) {
        if (error) throw InputError(folder, error.message());
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code kind_error;
        // Following symbolic links, as a user expects of a link to a folder.
        const fs::file_status status = fs::status(it->path(), kind_error);
        if (kind_error) continue;
        if (fs::is_directory(status)) entries.push_back({name, true});
        else if (fs::is_regular_file(status) && has_extension(name, extensions)) entries.push_back({name, false});
    }
    std::sort(entries.begin(), entries.end(), [](const FolderEntry& a, const FolderEntry& b) {
        if (a.folder != b.folder) return a.folder;
        const std::string la = lowercase(a.name), lb = lowercase(b.name);
        return la != lb ? la < lb : a.name < b.name;
    });
    return entries;
}

std::string starting_folder(const std::string& field, const std::string& remembered) {
    // A bare name ("ccbn-points.ply", the fields' defaults) says nothing of a folder.
    const fs::path of_field = fs::path(field).parent_path();
    if (is_folder(of_field)) return absolute_folder(of_field.string());
    if (is_folder(remembered)) return absolute_folder(remembered);
    return absolute_folder(".");
}

std::string parent_folder(const std::string& folder) {
    const fs::path path = fs::path(folder).lexically_normal();
    // "/a/b/" has the filename "" and the parent "/a/b": drop the slash first.
    const fs::path trimmed = path.has_filename() || path == path.root_path() ? path : path.parent_path();
    return trimmed.has_parent_path() && trimmed != trimmed.root_path() ? trimmed.parent_path().string() : trimmed.string();
}

}  // namespace ccbn::viewer
