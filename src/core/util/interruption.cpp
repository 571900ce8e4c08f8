#include "util/interruption.h"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace ccbn {
namespace {

// Signal handlers may only touch lock-free atomics and call async-signal-safe
// functions (unlink, rmdir, raise): the registry is a fixed array of owned
// C strings, claimed and released with compare-exchange.
constexpr int kSlots = 512;
std::atomic<char*> temporaries[kSlots];
std::atomic<int> graceful_stops{0};
std::atomic<int> received{0};  // the signal number that asked for a stop

void remove_temporaries() {
    for (auto& slot : temporaries)
        if (char* path = slot.load()) ::unlink(path);
    for (int depth = 0; depth < 8; ++depth)  // then the folders ccbn made, inner ones first
        for (auto& slot : temporaries)
            if (char* path = slot.load()) ::rmdir(path);
}

void on_signal(int signal) {
    int none = 0;
    if (graceful_stops.load() > 0 && received.compare_exchange_strong(none, signal)) return;  // the first one
    remove_temporaries();
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

GracefulStop::GracefulStop() { ++graceful_stops; }
GracefulStop::~GracefulStop() { --graceful_stops; }

bool stop_requested() { return received.load() != 0; }

const char* stop_signal_name() {
    switch (received.load()) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "";
    }
}

void register_temporary(const std::string& path) {
    char* copy = ::strdup(path.c_str());
    for (auto& slot : temporaries) {
        char* empty = nullptr;
        if (slot.compare_exchange_strong(empty, copy)) return;
    }
    std::free(copy);  // more than kSlots at once: such a file is merely not cleaned up on a signal
}

void unregister_temporary(const std::string& path) {
    for (auto& slot : temporaries) {
        char* held = slot.load();
        if (held && path == held && slot.compare_exchange_strong(held, nullptr)) {
            std::free(held);
            return;
        }
    }
}

}  // namespace ccbn
