#pragma once
// Seconds since a point in time, for the timing splits in reports.
#include <chrono>

namespace ccbn {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Seconds on Clock from its epoch: on Linux CLOCK_MONOTONIC, the clock of
/// `perf record -k CLOCK_MONOTONIC` (and of glfwGetTime, from another origin).
inline double monotonic_seconds() {
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

}  // namespace ccbn
