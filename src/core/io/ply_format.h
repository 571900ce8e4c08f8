#pragma once
// A strict reader of PLY files (ascii, binary little and big endian): every
// element with every scalar and list property, each value as a double, which
// holds every PLY scalar type exactly. The header's counts are checked
// against the file's size before anything is allocated, rows are checked
// value by value, and anything after the last element is an error.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ccbn {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool is_integer(PlyType type);
const char* to_string(PlyType type);

struct PlyScalarColumn {
    std::string name;
    PlyType type;
    std::vector<double> values;  ///< one per row
};

struct PlyListColumn {
    std::string name;
    PlyType type;                ///< of the items
    std::vector<size_t> start;   ///< row r holds values[start[r] .. start[r + 1])
    std::vector<double> values;
};

struct PlyElementData {
    std::string name;
    size_t count = 0;
    std::vector<PlyScalarColumn> scalars;
    std::vector<PlyListColumn> lists;

    const PlyScalarColumn* scalar(const std::string& property) const;  ///< nullptr if absent
    const PlyListColumn* list(const std::string& property) const;
};

struct PlyData {
    std::vector<PlyElementData> elements;
    const PlyElementData* element(const std::string& name) const;  ///< nullptr if absent
};

/// \throw InputError naming `path`, the element, the row and the reason.
PlyData read_ply(std::string_view bytes, const std::string& path);

}  // namespace ccbn
