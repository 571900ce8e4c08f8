#pragma once
// Seconds since a point in time, for the timing splits in reports.
#include <chrono>

namespace ccbn {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace ccbn
