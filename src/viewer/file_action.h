#pragma once
// A panel button's file action: what happened, or why not, for the line
// under the buttons.
#include <exception>
#include <string>

namespace ccbn::viewer {

/// Runs action(); `error` becomes "" or the error's one line.
template <class Action>
void report_errors(std::string& error, const Action& action) {
    try {
        action();
        error.clear();
    } catch (const std::exception& e) {
        error = e.what();
    }
}

/// Runs action(path); `message` becomes "DONE PATH" or the error's one line.
template <class Action>
void run_file_action(const char* done, const std::string& path, std::string& message, const Action& action) {
    try {
        action(path);
        message = std::string(done) + " " + path;
    } catch (const std::exception& e) {
        message = e.what();
    }
}

}  // namespace ccbn::viewer
