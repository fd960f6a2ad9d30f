// isbs — fault injection and reliability analysis of the integrated self-powered
// brake system. Exit codes (README): 0 success, 1 a criterion failed, 2 bad input,
// 3 a failure at run time, 130 interrupted.

#include <iostream>
#include <map>

#include <CLI/CLI.hpp>

#include "commands.h"
#ifdef ISBS_WITH_MPI
#include "mpi_engine.h"
#endif
#include "input_error.h"
#include "version.h"

int main(int argc, char** argv) {
#ifdef ISBS_WITH_MPI
    const isbs::MpiSession mpi(argc, argv);
#endif
    CLI::App app{"isbs: fault-injection and reliability analysis of the integrated self-powered brake system"};
    app.set_version_flag("--version", std::string("isbs ") + ISBS_VERSION + " (" + ISBS_GIT_COMMIT + ")");
    app.require_subcommand(1);

    std::map<CLI::App*, isbs::cli::Command> commands;
    const auto add = [&](const char* name, const char* doc, auto adder) {
        CLI::App* command = app.add_subcommand(name, doc);
        commands[command] = adder(*command);
    };
    add("simulate", "simulate one landing and print its result", isbs::cli::add_simulate);
    add("run", "run a campaign: thousands of landings with faults; writes runs.csv and summary.json",
        isbs::cli::add_run);
    add("plan", "what a campaign will cost and prove: runs per stratum, landings, the zero-event bound, wall time",
        isbs::cli::add_plan);
    add("replay", "re-run one run of a campaign alone", isbs::cli::add_replay);
    add("merge", "merge the shards of a campaign (isbs run --shard K/N) into its outputs", isbs::cli::add_merge);
    add("report", "rebuild report.html and junit.xml of a finished campaign from its records", isbs::cli::add_report);
    add("params", "print the parameter table: key, unit, default, allowed range, doc", isbs::cli::add_params);
    add("size", "size pump and accumulator by the paper's method and check the scenario", isbs::cli::add_size);
    add("bench", "time landings and print landings per second", isbs::cli::add_bench);
    add("faults", "list the fault catalogue: ids, parameters with units and ranges, docs", isbs::cli::add_faults);
    add("configs", "list the redundancy configurations and their parameters", isbs::cli::add_configs);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : 2;
    }

    try {
        for (auto& [command, run] : commands)
            if (command->parsed()) return run();
    } catch (const isbs::InputError& error) {
        std::cerr << "isbs: error: " << error.what() << '\n';
        return 2;
    } catch (const std::exception& error) {  // IoError and any other failure at run time
        std::cerr << "isbs: failed: " << error.what() << '\n';
        return 3;
    }
    return 3;
}
