#pragma once
// Typed exceptions of the core library. Each carries a one-line message that
// the command line prints as is and the viewer shows in its panel.
#include <stdexcept>
#include <string>

namespace ccbn {

/// A file or argument the user gave cannot be used (missing, malformed, ...).
/// The message names the file (or option) and the reason.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    InputError(const std::string& source, const std::string& reason)
        : std::runtime_error(source + ": " + reason) {}
};

/// The input file cannot be opened: missing, unreadable or a directory
/// (the Python module raises OSError for it, ValueError for other input errors).
class FileAccessError : public InputError {
public:
    using InputError::InputError;
};

/// The caller stopped a run that has no usable state to hand back.
class CancelledError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Writing an output file failed; nothing partial is left behind.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    OutputError(const std::string& path, const std::string& reason)
        : std::runtime_error(path + ": " + reason) {}
};

/// A numerical procedure could not reach its goal (reported, never looped on).
class SolverError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace ccbn
