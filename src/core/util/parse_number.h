#pragma once
// Whole-string number parsing for option values: "12" is 12, "12x" is nothing.
#include <optional>
#include <string>

namespace ccbn {

std::optional<double> parse_double(const std::string& text);
std::optional<int> parse_int(const std::string& text);

}  // namespace ccbn
