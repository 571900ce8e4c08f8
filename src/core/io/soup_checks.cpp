#include "io/soup_checks.h"

#include <limits>

#include "util/errors.h"

namespace ccbn {

int checked_count(std::int64_t count, const std::string& what, size_t bytes, size_t min_bytes_each,
                  const std::string& where) {
    if (count < 0) throw InputError(where + "negative " + what + " count (" + std::to_string(count) + ")");
    if (count > std::numeric_limits<int>::max())
        throw InputError(where + std::to_string(count) + " " + what + " are more than ccbn can index (2^31 - 1)");
    if (static_cast<double>(count) * static_cast<double>(min_bytes_each) > static_cast<double>(bytes))
        throw InputError(where + "the header announces " + std::to_string(count) + " " + what +
                         " but the file holds only " + std::to_string(bytes) + " bytes (truncated, or a wrong count)");
    return static_cast<int>(count);
}

void throw_bad_coordinate(std::string_view token, const std::string& where) {
    if (token.empty()) throw InputError(where + "fewer than three coordinates");
    if (!parse_real(token)) throw InputError(where + "'" + std::string(token) + "' is not a number");
    throw InputError(where + "coordinate '" + std::string(token) + "' is not a finite number");
}

void throw_bad_index(std::string_view token, int vertex_count, const std::string& where) {
    if (token.empty()) throw InputError(where + "fewer vertex indices than announced");
    const std::optional<std::int64_t> index = parse_integer(token);
    if (!index) throw InputError(where + "'" + std::string(token) + "' is not a vertex index (an integer)");
    throw InputError(where + "refers to vertex " + std::string(token) + " but the file has " +
                     std::to_string(vertex_count) + " vertices");
}

}  // namespace ccbn
