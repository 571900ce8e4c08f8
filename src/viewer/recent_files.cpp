#include "recent_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "util/output_files.h"

namespace ccbn::viewer {

RecentFiles::RecentFiles(std::string store, size_t limit) : store_(std::move(store)), limit_(limit) {
    if (store_.empty()) return;
    std::ifstream in(store_);
    for (std::string line; std::getline(in, line) && paths_.size() < limit_;)
        if (!line.empty()) paths_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
    std::error_code error;
    const std::string absolute = std::filesystem::absolute(path, error).lexically_normal().string();
    const std::string entry = error ? path : absolute;
    paths_.erase(std::remove(paths_.begin(), paths_.end(), entry), paths_.end());
    paths_.insert(paths_.begin(), entry);
    if (paths_.size() > limit_) paths_.resize(limit_);
    if (store_.empty()) return;
    try {
        write_file_atomically(store_, [&](std::ostream& out) {
            for (const std::string& p : paths_) out << p << '\n';
        });
    } catch (const std::exception&) {
        // Remembering is a convenience: a read-only config folder costs only that.
    }
}

}  // namespace ccbn::viewer
