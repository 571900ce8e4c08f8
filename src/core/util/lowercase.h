#pragma once
// ASCII lower case, for the names users type in any case (file extensions,
// tab and mode names).
#include <algorithm>
#include <cctype>
#include <string>

namespace ccbn {

inline std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

}  // namespace ccbn
