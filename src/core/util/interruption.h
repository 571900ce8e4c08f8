#pragma once
// What SIGINT and SIGTERM do to a ccbn process. Signals are process-wide, so
// this is the one piece of global state in the library: the temporary files
// being written (removed on a signal, so no half output survives) and
// whether a run has asked to be told about the signal instead of ending.
#include <string>

namespace ccbn {

/// Installs the handlers for SIGINT and SIGTERM (the binaries, at start).
/// Without a GracefulStop alive, a signal removes the registered temporary
/// files and ends the process as the signal would have.
void install_interrupt_handlers();

/// While one is alive, the first SIGINT or SIGTERM only sets
/// stop_requested(): the run stops at its next step and writes what it has.
/// A second signal ends the process as above.
class GracefulStop {
public:
    GracefulStop();
    ~GracefulStop();
    GracefulStop(const GracefulStop&) = delete;
    GracefulStop& operator=(const GracefulStop&) = delete;
};

bool stop_requested();
/// The signal that asked for the stop ("SIGINT"), or "" if none did.
const char* stop_signal_name();

/// Temporary files and folders to remove if a signal ends the process.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

}  // namespace ccbn
