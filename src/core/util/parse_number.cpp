#include "util/parse_number.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace ccbn {
namespace {

std::string_view without_plus(std::string_view token) {
    if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
    return token;
}

}  // namespace

std::optional<double> parse_real(std::string_view token) {
    token = without_plus(token);
    if (token.empty()) return std::nullopt;
    double value = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (end != token.data() + token.size()) return std::nullopt;
    if (error == std::errc::result_out_of_range) {
        // from_chars leaves the value alone here; strtod tells overflow
        // (+-HUGE_VAL, i.e. inf) from underflow (0 or a subnormal).
        const std::string copy(token);
        return std::strtod(copy.c_str(), nullptr);
    }
    if (error != std::errc()) return std::nullopt;
    return value;
}

std::optional<double> parse_double(std::string_view token) {
    const std::optional<double> value = parse_real(token);
    if (value && std::isfinite(*value)) return value;
    return std::nullopt;
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
    token = without_plus(token);
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || error != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return value;
}

std::optional<int> parse_int(std::string_view token) {
    const std::optional<std::int64_t> value = parse_integer(token);
    if (!value || *value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max())
        return std::nullopt;
    return static_cast<int>(*value);
}

}  // namespace ccbn
