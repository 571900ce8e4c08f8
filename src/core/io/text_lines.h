#pragma once
// Line-by-line reading of a text file held in memory, with the line number
// of each line for error messages, and whitespace-separated tokens within a
// line. Views into the buffer: nothing is copied or allocated per line.
#include <string>
#include <string_view>

namespace ccbn {

/// The tokens of one line: next() returns them in turn, then "".
class LineTokens {
public:
    explicit LineTokens(std::string_view line) : rest_(line) {}
    std::string_view next();
    bool at_end();  ///< no token left
    std::string_view rest() const { return rest_; }

private:
    std::string_view rest_;
};

class TextLines {
public:
    /// `comment`: lines whose first token starts with it are skipped, and
    /// the part of a line after it is dropped ('\0': no comments).
    TextLines(std::string_view text, char comment);

    /// The next line with a token, without its comment; false at the end.
    bool next(std::string_view& line);
    int line_number() const { return line_number_; }  ///< of the last line returned (1-based)

private:
    std::string_view rest_;
    char comment_;
    int line_number_ = 0;
};

/// "line 12: " for messages.
std::string line_prefix(int line_number);

}  // namespace ccbn
