#include "frame_log.h"

#include <iomanip>
#include <ostream>

namespace ccbn::viewer {

FrameLog::FrameLog(const std::string& path) : path_(path) {
    output_.add(path, "--frame-log");
}

void FrameLog::write(double origin, const std::vector<double>& intervals) {
    output_.write(path_, [&](std::ostream& out) {
        out << "# ccbn-viewer frames: start_s on CLOCK_MONOTONIC, ms long, frame -1 is the load\n"
            << "frame,start_s,ms\n"
            << std::fixed;
        double start = origin;
        for (size_t k = 0; k < intervals.size(); ++k) {
            // Microseconds: perf's timestamps have them, and frames differ in them.
            out << static_cast<long>(k) - 1 << ',' << std::setprecision(6) << start << ',' << std::setprecision(3)
                << 1e3 * intervals[k] << '\n';
            start += intervals[k];
        }
    });
    output_.commit();
}

}  // namespace ccbn::viewer
