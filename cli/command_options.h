#pragma once
// What several commands share on the command line: the thread count and the lane
// width, each checked before any work starts (bad input: exit 2).

#include <string>

#include <CLI/CLI.hpp>

namespace isbs::cli {

/// `--threads N`, a whole number from 1 to kMaxThreads (thread_limit.h).
void add_threads_option(CLI::App& app, int& threads, const std::string& help = "OpenMP threads (default: all cores)");

/// The --threads value, or every core when it was not given (0).
int threads_or_all_cores(int threads);

/// `--lanes W`: landings integrated at once in SIMD lanes, one of the widths this CPU
/// runs (1 = one at a time); `width` keeps its value (the widest) when not given.
void add_lanes_option(CLI::App& app, int& width);

}  // namespace isbs::cli
