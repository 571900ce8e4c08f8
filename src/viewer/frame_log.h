#pragma once
// The viewer's frame times as a file (--frame-log), to line them up with a
// system-wide profile. On a shared virtual machine the slowest frames can be
// moments when the host stopped the machine's CPUs, or the one a thread of
// the frame was on, which no program can draw through; tests/frame_freezes.py
// tells them apart by comparing this log with `perf record -a -k
// CLOCK_MONOTONIC`, whose clock the starts are on.
//
//     # ccbn-viewer frames: start_s on CLOCK_MONOTONIC, ms long, frame -1 is the load
//     frame,start_s,ms
//     -1,24162.093325,6460.810
//     0,24168.554135,102.200
#include <string>
#include <vector>

#include "util/output_files.h"

namespace ccbn::viewer {

class FrameLog {
public:
    /// Checks the path now, as a run can last minutes; writes nothing yet.
    /// \throw OutputError naming the path and the reason.
    explicit FrameLog(const std::string& path);
    /// `intervals[0]` is the load (from `origin`, seconds on the monotonic
    /// clock, to the first frame); `intervals[k + 1]` is frame k, to the next
    /// one's start. \throw OutputError if the file cannot be written.
    void write(double origin, const std::vector<double>& intervals);

private:
    std::string path_;
    OutputFiles output_;
};

}  // namespace ccbn::viewer
