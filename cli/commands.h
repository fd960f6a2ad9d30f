#pragma once
// The subcommands of `isbs`. Each registers its options on the parent app and
// returns the function that runs it (its exit code).

#include <functional>

#include <CLI/CLI.hpp>

namespace isbs::cli {

using Command = std::function<int()>;

Command add_simulate(CLI::App& app);
Command add_params(CLI::App& app);
Command add_size(CLI::App& app);
Command add_bench(CLI::App& app);
Command add_faults(CLI::App& app);
Command add_configs(CLI::App& app);
Command add_run(CLI::App& app);
Command add_replay(CLI::App& app);
Command add_report(CLI::App& app);
Command add_merge(CLI::App& app);
Command add_plan(CLI::App& app);

}  // namespace isbs::cli
