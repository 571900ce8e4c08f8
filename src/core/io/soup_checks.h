#pragma once
// The checks the mesh readers share, with their messages: element counts a
// file cannot hold, coordinates that are not finite numbers, vertex indices
// out of range. `where` is called only to build a message ("f.off: line 12:
// vertex 3: "), so the per-value path allocates nothing.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "util/parse_number.h"

namespace ccbn {

/// A count from a header: not negative, at most what int indices address,
/// and at most `bytes` / `min_bytes_each` (a header announcing billions of
/// elements in a small file is truncated or wrong; nothing is allocated).
int checked_count(std::int64_t count, const std::string& what, size_t bytes, size_t min_bytes_each,
                  const std::string& where);

[[noreturn]] void throw_bad_coordinate(std::string_view token, const std::string& where);
[[noreturn]] void throw_bad_index(std::string_view token, int vertex_count, const std::string& where);

/// A coordinate token: a finite number.
template <class Where>
double parse_coordinate(std::string_view token, const Where& where) {
    const std::optional<double> value = parse_real(token);
    if (!value || !std::isfinite(*value)) throw_bad_coordinate(token, where());
    return *value;
}

/// A 0-based vertex index token, in [0, vertex_count).
template <class Where>
int parse_vertex_index(std::string_view token, int vertex_count, const Where& where) {
    const std::optional<std::int64_t> index = parse_integer(token);
    if (!index || *index < 0 || *index >= vertex_count) throw_bad_index(token, vertex_count, where());
    return static_cast<int>(*index);
}

}  // namespace ccbn
