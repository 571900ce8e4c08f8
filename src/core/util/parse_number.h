#pragma once
// Whole-token number parsing, locale-independent and exact (std::from_chars:
// a decimal is read as the nearest double, so the numbers in a file reach
// the engine as written). "12" is 12, "12x" is nothing.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ccbn {

/// Any double the token spells, including nan and inf (which the file
/// readers reject with their own reason); a leading '+' is accepted; a
/// decimal beyond the double range reads as +-inf, below it as 0.
std::optional<double> parse_real(std::string_view token);
/// A finite double, or nothing (option values).
std::optional<double> parse_double(std::string_view token);
/// A decimal integer that fits in 64 bits.
std::optional<std::int64_t> parse_integer(std::string_view token);
/// A decimal integer that fits in an int.
std::optional<int> parse_int(std::string_view token);

}  // namespace ccbn
