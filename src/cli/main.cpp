// ccbn: the command line over the core engine.
#include <CLI/CLI.hpp>
#include <iostream>

#include "analyze_command.h"
#include "batch_command.h"
#include "bench_command.h"
#include "compare_command.h"
#include "density_command.h"
#include "remesh_command.h"
#include "rpd_command.h"
#include "sample_command.h"
#include "snapshot_command.h"
#include "subdivide_command.h"
#include "util/errors.h"
#include "util/huge_pages.h"
#include "util/interruption.h"
#include "util/memory_reuse.h"

int main(int argc, char** argv) {
    ccbn::restart_with_huge_pages(argv);  // see huge_pages.h
    ccbn::keep_freed_memory_for_reuse();
    ccbn::install_interrupt_handlers();
    CLI::App app{"ccbn: capacity-constrained blue-noise sampling on surfaces"};
    app.require_subcommand(1);
    ccbn::cli::add_rpd_command(app);
    ccbn::cli::add_bench_command(app);
    ccbn::cli::add_snapshot_command(app);
    ccbn::cli::add_sample_command(app);
    ccbn::cli::add_analyze_command(app);
    ccbn::cli::add_compare_command(app);
    ccbn::cli::add_density_command(app);
    ccbn::cli::add_batch_command(app);
    ccbn::cli::add_subdivide_command(app);
    ccbn::cli::add_remesh_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // the command has said why
    } catch (const CLI::ParseError& e) {
        // Help and version go to CLI11's printer; a bad argument is an
        // error like any other: one line, exit 1.
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
        std::cerr << "ccbn: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "ccbn: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
