#include "util/output_files.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "util/errors.h"
#include "util/interruption.h"

namespace ccbn {
namespace fs = std::filesystem;
namespace {

/// `path` with every symlink in its last component followed (a dangling
/// link gives the path it points to, which will be created).
std::string follow_links(std::string path) {
    for (int depth = 0; depth < 40; ++depth) {
        struct stat info {};
        if (::lstat(path.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return path;
        std::error_code error;
        const fs::path link = fs::read_symlink(path, error);
        if (error) return path;
        path = link.is_absolute() ? link.string() : (fs::path(path).parent_path() / link).string();
    }
    return path;
}

std::string parent_folder(const std::string& canonical) {
    const std::string parent = fs::path(canonical).parent_path().string();
    return parent.empty() ? "/" : parent;
}

std::string temporary_name(const std::string& target) {
    static int counter = 0;
    const fs::path p(target);
    return (p.parent_path() / ("." + p.filename().string() + ".ccbn-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter++)))
        .string();
}

}  // namespace

bool OutputFiles::Identity::operator==(const Identity& other) const {
    if (exists && other.exists) return device == other.device && inode == other.inode;
    return canonical == other.canonical;
}

OutputFiles::Identity OutputFiles::identify(const std::string& path) {
    Identity id;
    std::error_code error;
    id.canonical = fs::weakly_canonical(fs::absolute(follow_links(path)), error).string();
    if (error) id.canonical = fs::absolute(path).lexically_normal().string();
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0) {
        id.exists = true;
        id.device = info.st_dev;
        id.inode = info.st_ino;
    }
    return id;
}

OutputFiles::~OutputFiles() {
    if (!committed_) roll_back();
}

void OutputFiles::add_input(const std::string& path) {
    if (path.empty()) return;
    const Identity id = identify(path);
    for (const Output& o : outputs_)
        if (o.target == id) throw OutputError(o.path, o.option + " would overwrite the input " + path);
    inputs_.push_back(id);
}

void OutputFiles::add(const std::string& path, const std::string& option) {
    if (path.empty()) throw OutputError(option, "an empty file name");
    Output out;
    out.path = path;
    out.option = option;
    out.target = identify(path);
    for (const Identity& input : inputs_)
        if (input == out.target) throw OutputError(path, option + " names an input of this command; it would be overwritten");
    for (const Output& other : outputs_)
        if (other.target == out.target)
            throw OutputError(path, option + " names the same file as " + other.option);
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0) {
        if (S_ISDIR(info.st_mode)) throw OutputError(path, option + ": is a directory");
        if (S_ISSOCK(info.st_mode)) throw OutputError(path, option + ": is a socket");
        out.in_place = !S_ISREG(info.st_mode);  // a device or FIFO
        if (out.in_place && ::access(path.c_str(), W_OK) != 0)
            throw OutputError(path, option + ": not writable (" + std::strerror(errno) + ")");
    }
    if (!out.in_place) {
        const std::string folder = parent_folder(out.target.canonical);
        if (!in_planned_folder(folder)) {
            if (!fs::is_directory(folder)) throw OutputError(path, option + ": the folder " + folder + " does not exist");
            if (::access(folder.c_str(), W_OK | X_OK) != 0)
                throw OutputError(path, option + ": the folder " + folder + " is not writable");
        }
    }
    outputs_.push_back(std::move(out));
}

void OutputFiles::add_folder(const std::string& path, const std::string& option) {
    const std::string canonical = identify(path).canonical;
    std::vector<std::string> missing;
    for (fs::path p = canonical; !fs::exists(p); p = p.parent_path()) {
        if (p == p.parent_path()) break;
        missing.push_back(p.string());
    }
    if (fs::exists(canonical) && !fs::is_directory(canonical))
        throw OutputError(path, option + ": exists and is not a folder");
    const std::string existing = missing.empty() ? canonical : parent_folder(missing.back());
    if (!fs::is_directory(existing)) throw OutputError(path, option + ": " + existing + " is not a folder");
    if (::access(existing.c_str(), W_OK | X_OK) != 0) throw OutputError(path, option + ": " + existing + " is not writable");
    std::reverse(missing.begin(), missing.end());  // parents first
    for (const std::string& m : missing)
        if (std::find(planned_folders_.begin(), planned_folders_.end(), m) == planned_folders_.end())
            planned_folders_.push_back(m);
}

bool OutputFiles::in_planned_folder(const std::string& folder) const {
    return std::find(planned_folders_.begin(), planned_folders_.end(), folder) != planned_folders_.end();
}

void OutputFiles::make_planned_folders() {
    for (const std::string& folder : planned_folders_) {
        if (fs::is_directory(folder)) continue;
        register_temporary(folder);
        if (::mkdir(folder.c_str(), 0777) != 0) {
            unregister_temporary(folder);
            throw OutputError(folder, std::string("cannot create the folder: ") + std::strerror(errno));
        }
        made_folders_.push_back(folder);
    }
    planned_folders_.clear();
}

OutputFiles::Output& OutputFiles::find(const std::string& path) {
    for (Output& o : outputs_)
        if (o.path == path) return o;
    throw std::logic_error("OutputFiles::write: " + path + " was not added");
}

void OutputFiles::write(const std::string& path, const std::function<void(std::ostream&)>& fill) {
    Output& out = find(path);
    if (out.in_place) {
        std::ostringstream buffer;
        fill(buffer);
        out.bytes = buffer.str();
        out.written = true;
        return;
    }
    make_planned_folders();
    if (out.temporary.empty()) {
        out.temporary = temporary_name(out.target.canonical);
        register_temporary(out.temporary);
    }
    auto fail = [&](const std::string& reason) {
        std::remove(out.temporary.c_str());
        throw OutputError(path, reason);
    };
    std::ofstream file(out.temporary, std::ios::binary | std::ios::trunc);
    if (!file) fail(std::string("cannot create a file in its folder: ") + std::strerror(errno));
    try {
        fill(file);
        file.flush();
    } catch (...) {
        file.close();
        std::remove(out.temporary.c_str());
        throw;
    }
    if (!file) fail(std::string("writing failed: ") + std::strerror(errno));
    file.close();
    if (!file) fail(std::string("writing failed: ") + std::strerror(errno));
    out.written = true;
}

void OutputFiles::commit() {
    // Devices and FIFOs first: they can fail (a full disk, /dev/full) while
    // nothing else has been put in place yet.
    for (Output& out : outputs_) {
        if (!out.written || !out.in_place) continue;
        std::ofstream device(out.path, std::ios::binary);
        device.write(out.bytes.data(), static_cast<std::streamsize>(out.bytes.size()));
        device.flush();
        if (!device) throw OutputError(out.path, std::string("writing failed: ") + std::strerror(errno));
    }
    for (Output& out : outputs_) {
        if (!out.written || out.in_place) continue;
        if (std::rename(out.temporary.c_str(), out.target.canonical.c_str()) != 0)
            throw OutputError(out.path, std::string("cannot put the file in place: ") + std::strerror(errno));
        unregister_temporary(out.temporary);
        out.temporary.clear();
    }
    for (const std::string& folder : made_folders_) unregister_temporary(folder);
    committed_ = true;
}

void OutputFiles::roll_back() {
    for (Output& out : outputs_)
        if (!out.temporary.empty()) {
            std::remove(out.temporary.c_str());
            unregister_temporary(out.temporary);
        }
    for (auto it = made_folders_.rbegin(); it != made_folders_.rend(); ++it) {
        ::rmdir(it->c_str());  // only if empty
        unregister_temporary(*it);
    }
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
    OutputFiles files;
    files.add(path, "output");
    files.write(path, fill);
    files.commit();
}

}  // namespace ccbn
