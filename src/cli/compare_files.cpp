#include "compare_files.h"

namespace ccbn::cli {

CompareFiles::CompareFiles(const std::string& out, const std::vector<std::string>& inputs,
                           const std::vector<std::string>& names)
    : folder_(out) {
    for (const std::string& input : inputs) outputs_.add_input(input);
    outputs_.add_folder(out, "--out");
    for (const std::string& name : names) {
        const std::filesystem::path sub = std::filesystem::path(name).parent_path();
        if (!sub.empty()) outputs_.add_folder((folder_ / sub).string(), "--out");
        outputs_.add(path(name), "--out");
    }
}

void CompareFiles::write(const std::string& name, const std::function<void(std::ostream&)>& fill) {
    outputs_.write(path(name), fill);
}

void CompareFiles::write_png(const std::string& name, const render::Image& image) {
    write(name, [&](std::ostream& out) { render::encode_image(image, render::ImageFormat::Png, out); });
}

}  // namespace ccbn::cli
