#include "compare_command.h"

#include <iostream>
#include <set>
#include <sstream>

#include "cli_common.h"
#include "compare_files.h"
#include "compare_section.h"
#include "density/density_field.h"
#include "optimize/capacity_optimizer.h"
#include "render/image.h"
#include "util/errors.h"
#include "util/parse_number.h"

namespace ccbn::cli {
namespace {

struct CompareArguments {
    std::string mesh, density, out, methods = "ccbn,mps,fpo,cvt,capcvt,poisson,random";
    std::string sweep = "1000,2000,5000,10000,20000", size = "800x600";
    std::vector<std::string> points;  ///< NAME=FILE
    int n = 0, threads = 0;
    unsigned long seed = 1;
    bool quiet = false, paper = false;
};

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, separator);)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

std::vector<int> parse_sweep(const std::string& text) {
    std::vector<int> sizes;
    if (text == "none") return sizes;
    for (const std::string& part : split(text, ',')) {
        const std::optional<int> n = parse_int(part);
        if (!n || *n < 1) throw InputError("--sweep", "expected point counts like 1000,2000 (or none), got '" + part + "'");
        sizes.push_back(*n);
    }
    return sizes;
}

/// --points NAME=FILE: a column for a point set made by another tool.
std::vector<ExternalPoints> parse_external(const std::vector<std::string>& specs, const std::vector<SamplingMethod>& methods) {
    std::vector<ExternalPoints> external;
    std::set<std::string> names;
    for (SamplingMethod m : methods) names.insert(to_string(m));
    for (const std::string& spec : specs) {
        const size_t equals = spec.find('=');
        const std::string name = spec.substr(0, equals);
        const bool word = !name.empty() && name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == std::string::npos;
        if (equals == std::string::npos || !word || equals + 1 == spec.size())
            throw InputError("--points", "expected NAME=FILE with a NAME of letters, digits, _ and -, got '" + spec + "'");
        if (!names.insert(name).second) throw InputError("--points", "the name '" + name + "' is taken");
        external.push_back({name, spec.substr(equals + 1), {}});
    }
    return external;
}

struct Section {
    std::string label;    ///< "uniform", "lfs", ...
    std::string density;  ///< the --density spec
    std::string prefix;
};

std::vector<Section> sections_of(const CompareArguments& args) {
    if (!args.paper) return {{args.density.empty() ? "as loaded" : args.density, args.density, ""}};
    const std::string adaptive = args.density.empty() ? "lfs" : args.density;
    return {{"uniform", "uniform", "uniform/"}, {adaptive, adaptive, "adaptive/"}};
}

void run_compare(const CompareArguments& args) {
    auto threads = limit_threads(args.threads);
    CompareSettings settings;
    for (const std::string& name : split(args.methods, ',')) settings.methods.push_back(parse_sampling_method(name));
    settings.external = parse_external(args.points, settings.methods);
    if (settings.methods.empty() && settings.external.empty())
        throw InputError("--methods", "name at least one method (or give --points)");
    settings.n = args.n;
    settings.seed = args.seed;
    settings.sweep = parse_sweep(args.sweep);
    settings.size = args.size;
    render::parse_image_size(args.size);  // fail early on a bad size
    const std::vector<Section> sections = sections_of(args);

    std::vector<std::string> inputs = {args.mesh}, names = {"report.md"};
    for (const Section& s : sections) {
        const DensitySpec spec = parse_density_spec(s.density);
        if (spec.mode == DensityMode::File) inputs.push_back(spec.file);
        const std::vector<std::string> files = section_files(settings, s.prefix);
        names.insert(names.end(), files.begin(), files.end());
    }
    for (const ExternalPoints& e : settings.external) inputs.push_back(e.path);
    CompareFiles files(args.out, inputs, names);
    for (ExternalPoints& e : settings.external) e.set = read_point_set(e.path);

    const int stages = static_cast<int>(sections.size()) * section_stages(settings);
    int stage = 0;
    auto progress = [&](const std::string& what) {
        ++stage;
        if (!args.quiet) std::cerr << "ccbn compare: [" << stage << "/" << stages << "] " << what << std::endl;
    };
    std::vector<report::CompareSummary> summaries;
    for (const Section& s : sections) {
        LoadedMesh loaded = load_mesh_with_density(args.mesh, s.density);
        validate_point_count(loaded.mesh, args.n);
        for (int n : settings.sweep) validate_point_count(loaded.mesh, n);
        summaries.push_back(run_compare_section(loaded.mesh, s.label, s.prefix, settings, files, progress));
        summaries.back().mesh = args.mesh;
    }
    files.write("report.md", [&](std::ostream& out) {
        if (args.paper) report::write_paper_markdown(summaries, out);
        else report::write_compare_markdown(summaries.front(), out);
    });
    files.commit();
    if (!args.quiet) std::cerr << "ccbn compare: wrote " << files.path("report.md") << '\n';
}

}  // namespace

void add_compare_command(CLI::App& app) {
    auto args = std::make_shared<CompareArguments>();
    CLI::App* cmd = app.add_subcommand("compare", "Compare ccbn with the baselines: table, spectra, figures (report.md)");
    cmd->add_option("mesh", args->mesh, "Mesh file")->required();
    cmd->add_option("-n", args->n, "Number of points")->required()->check(point_count_check());
    cmd->add_option("--methods", args->methods, "Comma-separated: ccbn, mps, fpo, cvt, capcvt, poisson, random");
    cmd->add_option("--points", args->points, "NAME=FILE: a point set from another tool as one more column (repeatable)");
    cmd->add_option("--out", args->out, "Output folder (created if missing)")->required();
    cmd->add_option("--sweep", args->sweep, "Point counts of the capacity-std and time sweep, or none");
    cmd->add_option("--seed", args->seed, "Random seed");
    cmd->add_option("--density", args->density, std::string(kDensityHelp) + "; with --paper the adaptive one (default lfs)");
    cmd->add_flag("--paper", args->paper,
                  "The paper's Section 5: uniform and adaptive density, laid out as its Figures 11-13 and 8");
    cmd->add_option("--size", args->size, "Size of the pictures, WIDTHxHEIGHT");
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
    cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
    cmd->callback([args] { run_compare(*args); });
}

}  // namespace ccbn::cli
