#include "io/text_lines.h"

#include <string>

namespace ccbn {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

std::string_view LineTokens::next() {
    size_t start = 0;
    while (start < rest_.size() && is_space(rest_[start])) ++start;
    size_t end = start;
    while (end < rest_.size() && !is_space(rest_[end])) ++end;
    std::string_view token = rest_.substr(start, end - start);
    rest_.remove_prefix(end);
    return token;
}

bool LineTokens::at_end() {
    size_t start = 0;
    while (start < rest_.size() && is_space(rest_[start])) ++start;
    rest_.remove_prefix(start);
    return rest_.empty();
}

TextLines::TextLines(std::string_view text, char comment) : rest_(text), comment_(comment) {}

bool TextLines::next(std::string_view& line) {
    while (!rest_.empty()) {
        const size_t newline = rest_.find('\n');
        std::string_view raw = rest_.substr(0, newline);
        rest_.remove_prefix(newline == std::string_view::npos ? rest_.size() : newline + 1);
        ++line_number_;
        if (comment_ != '\0') raw = raw.substr(0, raw.find(comment_));
        if (!LineTokens(raw).at_end()) {
            line = raw;
            return true;
        }
    }
    return false;
}

std::string line_prefix(int line_number) { return "line " + std::to_string(line_number) + ": "; }

}  // namespace ccbn
