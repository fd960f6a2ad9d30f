#pragma once
// What several commands share on the command line: the thread count and the output
// folder, each checked before any work starts (bad input: exit 2).

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace isbs::cli {

/// The most threads a command accepts (far above any machine's cores).
inline constexpr int kMaxThreads = 1024;

/// `--threads N`, a whole number from 1 to kMaxThreads.
void add_threads_option(CLI::App& app, int& threads, const std::string& help = "OpenMP threads (default: all cores)");

/// `--lanes W`: landings integrated at once in SIMD lanes, one of the widths this CPU
/// runs (1 = one at a time); `width` keeps its value (the widest) when not given.
void add_lanes_option(CLI::App& app, int& width);

/// Creates `folder` (and its parents) and checks that files can be written into it;
/// InputError naming it and the reason otherwise (a file in the way, no permission).
/// Creates nothing when the check fails before the folder exists.
void prepare_output_folder(const std::string& folder);

/// Checks, before any work, that a campaign of `slots` records of `record_length`
/// doubles fits: its checkpoint on the disk that holds `folder` (less `existing_bytes`
/// already written), and — when the command computes statistics — their per-run rows
/// in this machine's memory. InputError with both sizes otherwise.
void check_campaign_fits(const std::string& folder, std::size_t slots, std::size_t record_length,
                         std::uintmax_t existing_bytes, bool statistics);

}  // namespace isbs::cli
