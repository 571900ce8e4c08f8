#pragma once
// The meshes and sessions opened last, newest first, kept in a text file of
// one path per line in the config folder.
#include <string>
#include <vector>

namespace ccbn::viewer {

class RecentFiles {
public:
    static constexpr size_t kLimit = 10;
    /// Reads `store` ("" keeps nothing between runs); a missing or
    /// unreadable store is an empty list.
    explicit RecentFiles(std::string store = "");
    /// `path` goes to the front (absolute), once; the store is rewritten.
    void add(const std::string& path);
    const std::vector<std::string>& paths() const { return paths_; }

private:
    std::string store_;
    std::vector<std::string> paths_;
};

}  // namespace ccbn::viewer
