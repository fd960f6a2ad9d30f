#include "command_options.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "batch_landing.h"
#include "input_error.h"

namespace isbs::cli {

void add_threads_option(CLI::App& app, int& threads, const std::string& help) {
    app.add_option("--threads", threads, help)->check(CLI::Validator(
        [](std::string& text) -> std::string {
            int value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error == std::errc() && end == text.data() + text.size() && value >= 1 && value <= kMaxThreads)
                return "";
            return "a whole number from 1 to " + std::to_string(kMaxThreads) + ", got '" + text + "'";
        },
        "1 … " + std::to_string(kMaxThreads)));
}

void add_lanes_option(CLI::App& app, int& width) {
    std::string choices;
    for (const int w : available_lane_widths()) choices += (choices.empty() ? "" : ", ") + std::to_string(w);
    app.add_option("--lanes", width,
                   "landings integrated at once in SIMD lanes (" + choices + "; default the widest, " +
                       std::to_string(widest_lane_width()) + "); the results are the same bits at every width")
        ->check(CLI::Validator(
            [choices](std::string& text) -> std::string {
                int value = 0;
                const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
                if (error == std::errc() && end == text.data() + text.size() && lane_width_available(value)) return "";
                return "one of the lane widths this CPU runs (" + choices + "), got '" + text + "'";
            },
            choices));
}

void prepare_output_folder(const std::string& folder) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error))
        throw InputError({folder, 0, "--out"}, "not a folder (a file is in the way)");
    fs::create_directories(folder, error);
    // Another process (an MPI rank) may create it at the same moment: what counts is that it exists.
    if (error && !fs::is_directory(folder))
        throw InputError({folder, 0, "--out"}, "cannot create the output folder: " + error.message());
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError({folder, 0, "--out"}, std::string("cannot write into the output folder: ") + std::strerror(errno));
}

namespace {

std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
    return text;
}

/// The folder itself, or the nearest parent that exists (where it will be created).
std::string existing_ancestor(const std::string& folder) {
    std::filesystem::path path = std::filesystem::absolute(folder);
    std::error_code error;
    while (!std::filesystem::exists(path, error) && path.has_parent_path() && path != path.parent_path())
        path = path.parent_path();
    return path.string();
}

}  // namespace

void check_campaign_fits(const std::string& folder, std::size_t slots, std::size_t record_length,
                         std::uintmax_t existing_bytes, bool statistics) {
    const double checkpoint_bytes = static_cast<double>(slots) * static_cast<double>(record_length) * sizeof(double);
    struct statvfs disk {};
    if (::statvfs(existing_ancestor(folder).c_str(), &disk) == 0) {
        const double free_bytes = static_cast<double>(disk.f_bavail) * static_cast<double>(disk.f_frsize);
        if (checkpoint_bytes - static_cast<double>(existing_bytes) > free_bytes)
            throw InputError({folder, 0, "--out"}, "the campaign's records need " + gigabytes(checkpoint_bytes) +
                                                       " and only " + gigabytes(free_bytes) +
                                                       " are free there (fewer runs, or shards on several disks)");
    }
    // The statistics hold every run's row (and sort copies of its values): about this much a record.
    constexpr double kStatisticsBytesPerRecord = 256;
    const double memory_bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    const double needed = static_cast<double>(slots) * kStatisticsBytesPerRecord;
    if (statistics && memory_bytes > 0 && needed > memory_bytes)
        throw InputError({folder, 0, "runs"}, "the statistics of " + std::to_string(slots) + " records need about " +
                                                  gigabytes(needed) + " of memory and this machine has " +
                                                  gigabytes(memory_bytes) + " (fewer runs per campaign)");
}

}  // namespace isbs::cli
