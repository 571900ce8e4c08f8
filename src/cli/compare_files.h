#pragma once
// The files `ccbn compare` writes into its folder, all declared before any
// work and put in place together at the end (OutputFiles).
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "render/image.h"
#include "util/output_files.h"

namespace ccbn::cli {

class CompareFiles {
public:
    /// `inputs` are the files compare reads (the mesh, point sets, a density file).
    CompareFiles(const std::string& out, const std::vector<std::string>& inputs, const std::vector<std::string>& names);
    std::string path(const std::string& name) const { return (folder_ / name).string(); }
    void write(const std::string& name, const std::function<void(std::ostream&)>& fill);
    void write_png(const std::string& name, const render::Image& image);
    void commit() { outputs_.commit(); }

private:
    std::filesystem::path folder_;
    OutputFiles outputs_;
};

}  // namespace ccbn::cli
