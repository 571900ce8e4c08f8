// ccbn batch: the same sampling over many meshes, for data sets. One output
// and one JSON line per mesh; a failing mesh is reported and the others go
// on; a rerun skips the meshes whose points are written already.
#include "batch_command.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "cli_common.h"
#include "io/input_file.h"
#include "io/text_lines.h"
#include "sample_job.h"
#include "util/errors.h"
#include "util/lowercase.h"
#include "util/output_files.h"

namespace ccbn::cli {
namespace {

namespace fs = std::filesystem;

struct BatchArguments {
    std::string input, out;
    int jobs = 1, threads = 0;
    SampleOptions options;
};

bool is_mesh_file(const fs::path& path) {
    const std::string ext = lowercase(path.extension().string());
    return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

/// The meshes of a folder (sorted), or of a list file (one path a line,
/// relative to the list's folder, '#' comments).
std::vector<std::string> batch_meshes(const std::string& input) {
    std::vector<std::string> meshes;
    if (fs::is_directory(input)) {
        for (const auto& entry : fs::directory_iterator(input))
            if (entry.is_regular_file() && is_mesh_file(entry.path())) meshes.push_back(entry.path().string());
        std::sort(meshes.begin(), meshes.end());
        if (meshes.empty()) throw InputError(input, "the folder holds no .off, .obj, .ply or .stl file");
        return meshes;
    }
    const std::string text = read_input_file(input);
    TextLines lines(without_byte_order_mark(text), '#');
    std::string_view line;
    while (lines.next(line)) {
        LineTokens tokens(line);
        const fs::path path(std::string(tokens.next()));
        meshes.push_back((path.is_absolute() ? path : fs::path(input).parent_path() / path).string());
    }
    if (meshes.empty()) throw InputError(input, "the list names no mesh");
    return meshes;
}

struct BatchItem {
    std::string mesh, output, report;
};

/// Output names by the meshes' stems, which must be distinct.
std::vector<BatchItem> batch_items(const std::vector<std::string>& meshes, const std::string& out) {
    std::vector<BatchItem> items;
    std::set<std::string> stems;
    for (const std::string& mesh : meshes) {
        const std::string stem = fs::path(mesh).stem().string();
        if (!stems.insert(stem).second)
            throw InputError(mesh, "another mesh of the batch has the name " + stem + " (its output would be the same)");
        items.push_back({mesh, (fs::path(out) / (stem + ".ply")).string(), (fs::path(out) / (stem + ".json")).string()});
    }
    return items;
}

nlohmann::json run_item(const BatchItem& item, const SampleOptions& options) {
    nlohmann::json line = {{"mesh", item.mesh}, {"output", item.output}};
    if (fs::exists(item.output)) {
        line["status"] = "done before";
        return line;
    }
    try {
        SampleOptions quiet = options;
        quiet.quiet = true;
        SampleJob job;
        job.mesh = item.mesh, job.output = item.output, job.report = item.report;
        const SampleJobOutcome outcome = run_sample_job(job, quiet);
        line["status"] = outcome.result.converged ? "converged" : "stopped short";
        if (!outcome.result.converged) line["message"] = outcome.result.message;
        line["n"] = outcome.result.points.size();
        line["seconds"] = outcome.result.seconds;
        line["capacity_rel_std"] = outcome.analysis.capacity.relative_std;
        line["capacity_max_rel_err"] = outcome.analysis.capacity.max_relative_error;
        line["report"] = item.report;
    } catch (const std::exception& e) {
        line["status"] = "failed";
        line["error"] = e.what();
    }
    return line;
}

int run_batch(const BatchArguments& args) {
    auto threads = limit_threads(args.threads);
    if (args.jobs < 1) throw InputError("--jobs", "must be at least 1");
    sample_request(args.options);  // bad options fail once, before any mesh
    const std::vector<BatchItem> items = batch_items(batch_meshes(args.input), args.out);
    std::error_code error;  // made before the meshes, which run in parallel into it
    fs::create_directories(args.out, error);
    if (!fs::is_directory(args.out)) throw OutputError(args.out, "--out: cannot make the folder (" + error.message() + ")");

    std::vector<nlohmann::json> lines(items.size());
    std::atomic<size_t> next{0}, done{0};
    std::mutex print;
    auto worker = [&] {
        for (size_t k = next++; k < items.size(); k = next++) {
            lines[k] = run_item(items[k], args.options);
            std::lock_guard<std::mutex> lock(print);
            std::cout << lines[k].dump() << std::endl;
            std::cerr << "ccbn batch: [" << ++done << "/" << items.size() << "] " << items[k].mesh << ": "
                      << lines[k]["status"].get<std::string>() << '\n';
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::min<int>(args.jobs, static_cast<int>(items.size())); ++j) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();

    const std::string summary = (fs::path(args.out) / "batch.jsonl").string();
    write_file_atomically(summary, [&](std::ostream& out) {
        for (const nlohmann::json& line : lines) out << line.dump() << '\n';
    });
    auto count = [&](const char* status) {
        return std::count_if(lines.begin(), lines.end(), [&](const nlohmann::json& l) { return l["status"] == status; });
    };
    const auto failed = count("failed"), short_runs = count("stopped short");
    std::cerr << "ccbn batch: " << count("converged") << " converged, " << short_runs << " stopped short, " << failed
              << " failed, " << count("done before") << " done before -> " << summary << '\n';
    return failed > 0 ? 1 : short_runs > 0 ? 2 : 0;
}

}  // namespace

void add_batch_command(CLI::App& app) {
    auto args = std::make_shared<BatchArguments>();
    CLI::App* cmd = app.add_subcommand("batch", "Sample every mesh of a folder or list: one output and JSON line each");
    cmd->add_option("input", args->input, "A folder of meshes, or a text file listing one mesh per line")->required();
    cmd->add_option("--out", args->out, "Output folder: <mesh>.ply, <mesh>.json and batch.jsonl")->required();
    cmd->add_option("--jobs", args->jobs, "Meshes sampled at once (they share the worker threads)");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    add_sample_options(cmd, args->options);
    cmd->callback([args] {
        int code = run_batch(*args);
        if (code != 0) throw CLI::RuntimeError(code);
    });
}

}  // namespace ccbn::cli
