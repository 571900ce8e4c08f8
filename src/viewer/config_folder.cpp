#include "config_folder.h"

#include <cstdlib>
#include <filesystem>

namespace ccbn::viewer {

std::string config_file(const std::string& name) {
    namespace fs = std::filesystem;
    const char* config = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    fs::path folder;
    if (config && *config) folder = fs::path(config) / "ccbn";
    else if (home && *home) folder = fs::path(home) / ".config" / "ccbn";
    else return "";
    std::error_code error;
    fs::create_directories(folder, error);
    if (error || !fs::is_directory(folder, error)) return "";
    return (folder / name).string();
}

}  // namespace ccbn::viewer
