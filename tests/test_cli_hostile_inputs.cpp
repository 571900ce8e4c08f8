// The `ccbn` binary fed what a new user might feed it: broken meshes, outputs
// that are devices, links, folders or inputs, interrupts. Each case checks the
// exit code, that the error is one line naming the file and the reason, and
// what is (or is not) left on disk.
#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bad_mesh_files.h"
#include "temp_dir.h"

namespace ccbn {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int exit_code = -1;  ///< -1 if a signal ended it
    int signal = 0;
    std::string err;
};

/// Runs ccbn with `args`, stderr captured. With `signal_to_send`, the signal
/// goes to the process once its stderr contains `signal_after` (progress
/// lines), so that it arrives at a known stage on any machine.
CliRun run_ccbn(const std::vector<std::string>& args, const std::string& work, int signal_to_send = 0,
             const std::string& signal_after = "") {
    const std::string err_path = work + "/.stderr";
    pid_t child = fork();
    if (child == 0) {
        const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 2);
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        std::vector<std::string> all = {CCBN_BINARY};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        _exit(127);
    }
    if (signal_to_send != 0) {
        for (int waited = 0; waited < 120000; waited += 20) {
            ::usleep(20000);
            std::ifstream so_far(err_path);
            std::string text((std::istreambuf_iterator<char>(so_far)), std::istreambuf_iterator<char>());
            if (text.find(signal_after) != std::string::npos) break;
        }
        ::kill(child, signal_to_send);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    CliRun run;
    if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
    std::ifstream in(err_path);
    std::ostringstream text;
    text << in.rdbuf();
    run.err = text.str();
    fs::remove(err_path);
    return run;
}

/// Exit 1 and one line (ccbn: ...), naming `names` and the reason.
void expect_one_line_error(const CliRun& run, const std::string& names, const std::string& reason) {
    EXPECT_EQ(run.exit_code, 1) << run.err;
    std::string line = run.err;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    EXPECT_EQ(line.find('\n'), std::string::npos) << "more than one line:\n" << run.err;
    EXPECT_NE(line.find(names), std::string::npos) << "does not name " << names << ": " << line;
    EXPECT_NE(line.find(reason), std::string::npos) << "does not say '" << reason << "': " << line;
}

/// Files in `folder` (temporaries included), for "nothing was left" checks.
std::vector<std::string> listing(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const std::string kSphere = CCBN_ASSETS_DIR "/sphere966.off";

TEST(CliHostileInputs, BrokenMeshesEndWithOneLineAndNoOutput) {
    test::TempDir dir;
    for (const test::BadFile& bad : test::bad_files()) {
        SCOPED_TRACE(bad.name);
        const std::string mesh = dir.file(bad.name, bad.contents);
        const std::vector<std::string> before = listing(dir.path(""));
        const CliRun rpd = run_ccbn({"rpd", mesh, "--random", "10", "--cells-out", dir.path("cells.txt")}, dir.path(""));
        expect_one_line_error(rpd, mesh, bad.reason);
        const CliRun sample = run_ccbn({"sample", mesh, "-n", "10", "-o", dir.path("points.ply"), "--quiet"}, dir.path(""));
        expect_one_line_error(sample, mesh, bad.reason);
        const CliRun remesh = run_ccbn({"remesh", mesh, "-n", "10", "-o", dir.path("remesh.off"), "--quiet"}, dir.path(""));
        expect_one_line_error(remesh, mesh, bad.reason);
        EXPECT_EQ(listing(dir.path("")), before) << "a failed run left a file";
    }
}

TEST(CliHostileInputs, BadOptionValuesAreOneLine) {
    test::TempDir dir;
    const std::string out = dir.path("p.ply");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", out, "--density", "uniform:2"}, dir.path("")),
                          "--density", "uniform takes no ratio");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", out, "--density", dir.path("none.txt")}, dir.path("")),
                          dir.path("none.txt"), "no such file");
    expect_one_line_error(run_ccbn({"rpd", kSphere, "--points", dir.path("")}, dir.path("")), dir.path(""),
                          "is a directory");
    // Counts past int's range: once refused by CLI11 as "could not convert",
    // in two lines, exit 104, without the limit.
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "100000000000", "-o", out}, dir.path("")), "-n",
                          "more than ccbn takes (at most 20000000)");
    expect_one_line_error(run_ccbn({"rpd", kSphere, "--random", "99999999999999999999999"}, dir.path("")), "--random",
                          "more than ccbn takes");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "-99999999999999999999", "-o", out}, dir.path("")), "-n",
                          "at least 1");
    // Past int's range below zero: once "could not convert".
    expect_one_line_error(run_ccbn({"remesh", kSphere, "-n", "-10000000000", "-o", dir.path("r.off")}, dir.path("")),
                          "-n", "at least 1");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "1e4", "-o", out}, dir.path("")), "-n",
                          "'1e4' is not a whole number");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", out, "--seed", "x"}, dir.path("")), "--seed",
                          "Could not convert");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", out, "--no-such-option"}, dir.path("")),
                          "--no-such-option", "not expected");
    EXPECT_FALSE(fs::exists(out));
}

TEST(CliHostileInputs, OutputsAreCheckedBeforeAnyWork) {
    test::TempDir dir;
    const std::string points = dir.path("p.ply");
    // The same file for two outputs.
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", points, "--report", points}, dir.path("")),
                          points, "names the same file as -o");
    // An output that is an input (through another spelling of its path).
    const std::string mesh = dir.file("m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                                               "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::string mesh_bytes = read_bytes(mesh);
    fs::create_directory(dir.path("sub"));
    expect_one_line_error(run_ccbn({"sample", mesh, "-n", "3", "-o", dir.path("sub/../m.ply")}, dir.path("")), "m.ply",
                          "names an input");
    EXPECT_EQ(read_bytes(mesh), mesh_bytes);
    // A folder, and a folder that does not exist.
    fs::create_directory(dir.path("folder.ply"));
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", dir.path("folder.ply")}, dir.path("")),
                          "folder.ply", "is a directory");
    expect_one_line_error(run_ccbn({"sample", kSphere, "-n", "10", "-o", dir.path("no/such/x.ply")}, dir.path("")),
                          "x.ply", "does not exist");
    // A later output that cannot be written: the earlier ones are not left either.
    const std::string json = dir.path("a.json");
    std::ofstream(dir.path("one.xyz")) << "0 0 1\n1 0 0\n0 1 0\n";
    expect_one_line_error(run_ccbn({"analyze", kSphere, "--points", dir.path("one.xyz"), "--json", json, "--spectrum",
                                    dir.path("nodir/x.png")},
                                   dir.path("")),
                          "x.png", "does not exist");
    EXPECT_FALSE(fs::exists(json));
    // compare with a bad argument makes no folder.
    expect_one_line_error(run_ccbn({"compare", kSphere, "-n", "20", "--out", dir.path("cmp"), "--methods", "ccbn,magic"}, dir.path("")),
                          "--method", "unknown method");
    EXPECT_FALSE(fs::exists(dir.path("cmp")));
    // Image names say the format.
    expect_one_line_error(run_ccbn({"snapshot", kSphere, "-o", dir.path("x.bmp")}, dir.path("")), "x.bmp",
                          "unknown image extension");
    EXPECT_FALSE(fs::exists(points));
}

TEST(CliHostileInputs, RemeshChecksItsArgumentsAndItsOutputIsAMesh) {
    test::TempDir dir;
    const std::string out = dir.path("r.off");
    expect_one_line_error(run_ccbn({"remesh", kSphere, "-n", "50", "-o", dir.path("r.stl")}, dir.path("")), "r.stl",
                          "written as .ply, .off or .obj");
    expect_one_line_error(run_ccbn({"remesh", kSphere, "-o", out}, dir.path("")), "-n", "number of points");
    expect_one_line_error(run_ccbn({"remesh", kSphere, "--points", dir.path("none.ply"), "-o", out}, dir.path("")),
                          "none.ply", "no such file");
    std::ofstream(dir.path("nan.xyz")) << "0 0 1\nnan 0 0\n0 1 0\n";
    expect_one_line_error(run_ccbn({"remesh", kSphere, "--points", dir.path("nan.xyz"), "-o", out}, dir.path("")),
                          "nan.xyz", "non-finite");
    expect_one_line_error(run_ccbn({"remesh", kSphere, "-n", "50", "-o", out, "--report", out}, dir.path("")), "r.off",
                          "names the same file as -o");
    expect_one_line_error(
        run_ccbn({"remesh", kSphere, "--points", dir.path("nan.xyz"), "-o", out, "--compare", dir.path("cmp")}, dir.path("")),
        "--compare", "leave out --points");
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir.path("cmp")));

    // Too few points for a closed mesh still ends with a file and a report, not a crash.
    for (const char* n : {"1", "2", "3"}) {
        const CliRun tiny = run_ccbn({"remesh", kSphere, "-n", n, "-o", out, "--report", dir.path("r.json"), "--quiet"}, dir.path(""));
        EXPECT_EQ(tiny.exit_code, 0) << tiny.err;
    }
    // A remesh is a mesh like any other: it loads, samples and draws.
    const CliRun made = run_ccbn({"remesh", kSphere, "-n", "300", "-o", out, "--quiet"}, dir.path(""));
    ASSERT_EQ(made.exit_code, 0) << made.err;
    const CliRun drawn = run_ccbn({"snapshot", out, "--wireframe", "--size", "320x240", "-o", dir.path("r.png")}, dir.path(""));
    EXPECT_EQ(drawn.exit_code, 0) << drawn.err;
    EXPECT_GT(fs::file_size(dir.path("r.png")), 1000u);
    const CliRun again = run_ccbn({"remesh", out, "-n", "100", "-o", dir.path("again.obj"), "--quiet"}, dir.path(""));
    EXPECT_EQ(again.exit_code, 0) << again.err;
}

TEST(CliHostileInputs, DevicesFifosAndLinksAreWrittenNotReplaced) {
    test::TempDir dir;
    // /dev/null: written, still a device.
    CliRun null_run = run_ccbn({"rpd", kSphere, "--random", "20", "--cells-out", "/dev/null"}, dir.path(""));
    EXPECT_EQ(null_run.exit_code, 0) << null_run.err;
    struct stat info {};
    ASSERT_EQ(::stat("/dev/null", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
    // /dev/full: the write fails, with one line, and the device stays.
    expect_one_line_error(run_ccbn({"rpd", kSphere, "--random", "20", "--cells-out", "/dev/full"}, dir.path("")),
                          "/dev/full", "No space left");
    ASSERT_EQ(::stat("/dev/full", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
    // A FIFO gets the bytes in place.
    const std::string fifo = dir.path("pipe.txt");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    std::string received;
    pid_t reader = fork();
    if (reader == 0) {
        std::ifstream in(fifo);
        std::ofstream(fifo + ".got") << in.rdbuf();
        _exit(0);
    }
    CliRun fifo_run = run_ccbn({"rpd", kSphere, "--random", "20", "--cells-out", fifo}, dir.path(""));
    ::waitpid(reader, nullptr, 0);
    EXPECT_EQ(fifo_run.exit_code, 0) << fifo_run.err;
    ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
    EXPECT_EQ(std::count(std::istreambuf_iterator<char>(*std::make_unique<std::ifstream>(fifo + ".got")),
                         std::istreambuf_iterator<char>(), '\n'),
              20);
    // A symlink: its target is written, the link stays a link.
    const std::string target = dir.file("target.ply", "old");
    fs::create_symlink(target, dir.path("link.ply"));
    CliRun link_run = run_ccbn({"sample", kSphere, "-n", "20", "-o", dir.path("link.ply"), "--quiet"}, dir.path(""));
    EXPECT_EQ(link_run.exit_code, 0) << link_run.err;
    EXPECT_TRUE(fs::is_symlink(dir.path("link.ply")));
    EXPECT_EQ(read_bytes(target).substr(0, 3), "ply");
}

TEST(CliHostileInputs, JpegNamesGetJpegBytes) {
    test::TempDir dir;
    CliRun run = run_ccbn({"snapshot", kSphere, "--size", "64x48", "-o", dir.path("x.jpg")}, dir.path(""));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(read_bytes(dir.path("x.jpg")).substr(0, 3), "\xFF\xD8\xFF");
}

TEST(CliHostileInputs, FormerCrashesGiveAnswers) {
    test::TempDir dir;
    std::ofstream(dir.path("one.xyz")) << "0 0 10\n";
    CliRun one = run_ccbn({"analyze", kSphere, "--points", dir.path("one.xyz"), "--spectrum", dir.path("s.png")}, dir.path(""));
    EXPECT_EQ(one.exit_code, 0) << one.err;
    EXPECT_TRUE(fs::exists(dir.path("s.png")));
    const std::string flat = dir.file("flat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
    CliRun lfs = run_ccbn({"density", flat, "--mode", "lfs", "-o", dir.path("d.ply")}, dir.path(""));
    EXPECT_EQ(lfs.exit_code, 0) << lfs.err;
    EXPECT_NE(lfs.err.find("lies in one plane"), std::string::npos) << lfs.err;
}

TEST(CliHostileInputs, AnUnreachableToleranceStillWritesTheBestState) {
    test::TempDir dir;
    CliRun run = run_ccbn({"sample", kSphere, "-n", "100", "--capacity-tol", "1e-16", "-o", dir.path("p.ply"), "--quiet"},
                       dir.path(""));
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find("double precision"), std::string::npos) << run.err;
    EXPECT_TRUE(fs::exists(dir.path("p.ply")));
}

TEST(CliHostileInputs, InterruptsWriteTheBestStateOrLeaveNothing) {
    test::TempDir dir;
    const std::string bunny = CCBN_ASSETS_DIR "/bunny00.off";
    // The first SIGINT during sampling: the best state so far is written, exit 2.
    CliRun sample = run_ccbn({"sample", bunny, "-n", "30000", "--threads", "1", "-o", dir.path("p.ply")}, dir.path(""),
                          SIGINT, "weights");
    EXPECT_EQ(sample.exit_code, 2) << sample.err;
    EXPECT_NE(sample.err.find("interrupted by SIGINT"), std::string::npos) << sample.err;
    EXPECT_TRUE(fs::exists(dir.path("p.ply")));
    // The same during a remesh's sampling: the best state is remeshed and
    // written, exit 2, and no resampling round follows the stop.
    CliRun remesh = run_ccbn({"remesh", bunny, "-n", "15000", "--threads", "1", "-o", dir.path("r.off")}, dir.path(""),
                             SIGINT, "weights");
    EXPECT_EQ(remesh.exit_code, 2) << remesh.err;
    EXPECT_NE(remesh.err.find("interrupted by SIGINT"), std::string::npos) << remesh.err;
    EXPECT_EQ(remesh.err.find("resampled"), std::string::npos) << remesh.err;
    EXPECT_TRUE(fs::exists(dir.path("r.off")));
    // SIGTERM during a comparison (no graceful stop there): nothing is left,
    // neither the files written so far nor the folder.
    const std::vector<std::string> before = listing(dir.path(""));
    CliRun compare = run_ccbn({"compare", kSphere, "-n", "300", "--sweep", "1000,2000", "--out", dir.path("cmp")},
                           dir.path(""), SIGTERM, "[3/");
    EXPECT_EQ(compare.signal, SIGTERM) << "exit " << compare.exit_code << ": " << compare.err;
    EXPECT_EQ(listing(dir.path("")), before);
}

}  // namespace
}  // namespace ccbn

namespace ccbn {
namespace {

TEST(CliBatch, SamplesAFolderReportsAFailureGoesOnAndResumes) {
    test::TempDir dir;
    fs::create_directory(dir.path("in"));
    fs::copy_file(CCBN_ASSETS_DIR "/sphere966.off", dir.path("in/sphere.off"));
    fs::copy_file(CCBN_ASSETS_DIR "/eight.off", dir.path("in/eight.off"));
    std::ofstream(dir.path("in/broken.off")) << "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
    std::ofstream(dir.path("in/notes.txt")) << "not a mesh\n";
    CliRun first = run_ccbn({"batch", dir.path("in"), "--out", dir.path("out"), "-n", "200", "--jobs", "2"}, dir.path(""));
    EXPECT_EQ(first.exit_code, 1) << first.err;  // one mesh failed
    for (const char* name : {"sphere.ply", "sphere.json", "eight.ply", "eight.json", "batch.jsonl"})
        EXPECT_TRUE(fs::exists(dir.path(std::string("out/") + name))) << name;
    EXPECT_FALSE(fs::exists(dir.path("out/broken.ply")));
    const std::string summary = read_bytes(dir.path("out/batch.jsonl"));
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 3);
    EXPECT_NE(summary.find("\"status\":\"failed\""), std::string::npos);
    EXPECT_NE(summary.find("not a finite number"), std::string::npos);
    EXPECT_NE(first.err.find("[3/3]"), std::string::npos) << first.err;
    // A rerun skips what is written.
    fs::remove(dir.path("in/broken.off"));
    const std::string sphere_points = read_bytes(dir.path("out/sphere.ply"));
    CliRun second = run_ccbn({"batch", dir.path("in"), "--out", dir.path("out"), "-n", "200"}, dir.path(""));
    EXPECT_EQ(second.exit_code, 0) << second.err;
    EXPECT_NE(second.err.find("2 done before"), std::string::npos) << second.err;
    EXPECT_EQ(read_bytes(dir.path("out/sphere.ply")), sphere_points);
}

}  // namespace
}  // namespace ccbn
