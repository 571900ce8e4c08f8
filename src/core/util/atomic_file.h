#pragma once
// Outputs are written to a temporary file beside the target and renamed over
// it at the end, so a failed or interrupted write never leaves half a file.
#include <functional>
#include <ostream>
#include <string>

namespace ccbn {

/// Calls `write` with a stream to a temporary file, then renames it to `path`.
/// \throw OutputError naming `path` if it cannot be created or written; the
///        temporary file is removed. Exceptions from `write` propagate after cleanup.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

}  // namespace ccbn
