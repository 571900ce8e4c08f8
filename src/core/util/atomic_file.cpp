#include "util/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

#include "util/errors.h"

namespace ccbn {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
        if (!out) throw OutputError(path, std::string("cannot create the file: ") + std::strerror(errno));
        try {
            write(out);
            out.flush();
        } catch (...) {
            out.close();
            std::remove(temporary.c_str());
            throw;
        }
        if (!out) {
            std::remove(temporary.c_str());
            throw OutputError(path, "writing failed (disk full?)");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        int error = errno;
        std::remove(temporary.c_str());
        throw OutputError(path, std::string("cannot replace the file: ") + std::strerror(error));
    }
}

}  // namespace ccbn
