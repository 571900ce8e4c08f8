#include "io/input_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/errors.h"

namespace ccbn {

InputBytes::InputBytes(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        throw FileAccessError(path, errno == ENOENT ? "no such file" : std::string("cannot open: ") + std::strerror(errno));
    struct stat info {};
    if (::fstat(fd, &info) != 0 || S_ISDIR(info.st_mode)) {
        ::close(fd);
        throw FileAccessError(path, "is a directory, not a file");
    }
    if (S_ISREG(info.st_mode) && info.st_size > 0) {
        void* mapped = ::mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
        if (mapped != MAP_FAILED) {
            mapped_ = mapped;
            mapped_size_ = static_cast<size_t>(info.st_size);
            ::madvise(mapped_, mapped_size_, MADV_SEQUENTIAL);
            view_ = std::string_view(static_cast<const char*>(mapped_), mapped_size_);
            ::close(fd);
            return;
        }
    }
    char chunk[1 << 16];
    ssize_t got = 0;
    while ((got = ::read(fd, chunk, sizeof chunk)) > 0) read_.append(chunk, static_cast<size_t>(got));
    const int error = errno;
    ::close(fd);
    if (got < 0) throw InputError(path, std::string("reading failed: ") + std::strerror(error));
    view_ = read_;
}

InputBytes::~InputBytes() {
    if (mapped_) ::munmap(mapped_, mapped_size_);
}

std::string read_input_file(const std::string& path) { return std::string(InputBytes(path).view()); }

std::string_view without_byte_order_mark(std::string_view text) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
    return text;
}

}  // namespace ccbn
