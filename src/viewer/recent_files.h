#pragma once
// The meshes and sessions opened last (or the folder a file was last
// chosen in), newest first, kept in a text file of
// one path per line in the config folder.
#include <string>
#include <vector>

namespace ccbn::viewer {

class RecentFiles {
public:
    static constexpr size_t kLimit = 10;
    /// Reads `store` ("" keeps nothing between runs); a missing or
    /// unreadable store is an empty list. Keeps the newest `limit` paths.
    explicit RecentFiles(std::string store = "", size_t limit = kLimit);
    /// `path` goes to the front (absolute), once; the store is rewritten.
    void add(const std::string& path);
    const std::vector<std::string>& paths() const { return paths_; }

private:
    std::string store_;
    size_t limit_;
    std::vector<std::string> paths_;
};

}  // namespace ccbn::viewer
