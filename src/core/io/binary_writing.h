#pragma once
// Raw little-endian values for binary PLY files.
#include <cstring>
#include <ostream>

namespace ccbn {

template <class T>
void write_raw(std::ostream& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));  // little-endian machine: the file's order
    out.write(bytes, sizeof(T));
}

}  // namespace ccbn
