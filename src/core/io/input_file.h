#pragma once
// The whole of an input file in memory, read once: every reader parses from
// this buffer, so a reason such as "missing", "a directory" or "empty" is
// decided in one place.
#include <string>
#include <string_view>

namespace ccbn {

/// \throw InputError naming `path`: missing, unreadable, a directory.
std::string read_input_file(const std::string& path);

/// `text` without a leading UTF-8 byte order mark (some editors write one).
std::string_view without_byte_order_mark(std::string_view text);

}  // namespace ccbn
