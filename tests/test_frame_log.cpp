// The viewer's frame log: each row's start is the origin plus every interval
// before it, checked against sums worked here; the path is refused before a
// run and nothing is written until the end.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "frame_log.h"
#include "temp_dir.h"
#include "util/errors.h"
#include "util/stopwatch.h"

namespace ccbn::viewer {
namespace {

struct Row {
    long frame;
    double start_s, ms;
};

std::vector<Row> read_rows(const std::string& path, std::string& header) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // the comment
    EXPECT_EQ(line.substr(0, 2), "# ");
    std::getline(in, header);
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        Row r{};
        char comma1 = 0, comma2 = 0;
        fields >> r.frame >> comma1 >> r.start_s >> comma2 >> r.ms;
        EXPECT_TRUE(fields && comma1 == ',' && comma2 == ',') << line;
        rows.push_back(r);
    }
    return rows;
}

TEST(FrameLog, EachFrameStartsWhereTheIntervalsBeforeItEnd) {
    test::TempDir dir;
    const std::string path = dir.path("frames.csv");
    FrameLog log(path);
    const double origin = 24162.093325;
    const std::vector<double> intervals = {6.4608, 0.1022, 0.0055, 0.0417, 0.0000125};
    log.write(origin, intervals);
    std::string header;
    const std::vector<Row> rows = read_rows(path, header);
    EXPECT_EQ(header, "frame,start_s,ms");
    ASSERT_EQ(rows.size(), 5u);
    const double starts[] = {24162.093325, 24168.554125, 24168.656325, 24168.661825, 24168.703525};
    for (size_t k = 0; k < rows.size(); ++k) {
        EXPECT_EQ(rows[k].frame, static_cast<long>(k) - 1);  // the load is frame -1
        EXPECT_NEAR(rows[k].start_s, starts[k], 1e-6) << k;
        EXPECT_NEAR(rows[k].ms, 1e3 * intervals[k], 1e-3) << k;
    }
}

TEST(FrameLog, AMissingFolderIsRefusedBeforeTheRunAndNothingIsWrittenUntilTheEnd) {
    test::TempDir dir;
    EXPECT_THROW(FrameLog(dir.path("no/such/folder/frames.csv")), OutputError);
    const std::string path = dir.path("frames.csv");
    {
        FrameLog log(path);
        EXPECT_FALSE(std::filesystem::exists(path));
    }  // a run that ended before writing leaves no file
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::is_empty(dir.path(".")));
}

// The clock the log and the viewer's frame times are on (util/stopwatch.h).
TEST(FrameLog, TheMonotonicClockMovesForward) {
    const double before = monotonic_seconds();
    const double after = monotonic_seconds();
    EXPECT_GT(before, 0);
    EXPECT_GE(after, before);
}

}  // namespace
}  // namespace ccbn::viewer
