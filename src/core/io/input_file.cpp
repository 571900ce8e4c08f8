#include "io/input_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <sys/stat.h>

#include "util/errors.h"

namespace ccbn {

std::string read_input_file(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw FileAccessError(path, errno == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw FileAccessError(path, "is a directory, not a file");
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) throw FileAccessError(path, std::string("cannot open: ") + std::strerror(errno));
    // A regular file in one read into a buffer of its size; other files
    // (pipes, devices) in chunks until their end.
    std::string bytes;
    if (S_ISREG(info.st_mode)) {
        bytes.resize(static_cast<size_t>(info.st_size));
        bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file));
    }
    char chunk[1 << 16];
    size_t got = 0;
    while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.append(chunk, got);
    const bool failed = std::ferror(file);
    std::fclose(file);
    if (failed) throw InputError(path, "reading failed");
    return bytes;
}

std::string_view without_byte_order_mark(std::string_view text) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
    return text;
}

}  // namespace ccbn
