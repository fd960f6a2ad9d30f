#include "campaign_folder.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "atomic_file.h"
#include "input_error.h"
#include "memory_budget.h"
#include "record_codec.h"

namespace isbs {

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
            throw InputError({folder, 0, "--out"}, "the campaign's records need " + gigabytes_text(checkpoint_bytes) +
                                                       " and only " + gigabytes_text(free_bytes) +
                                                       " are free there (fewer runs, or shards on several disks)");
    }
    // The statistics hold every run's row (and sort copies of its values): about this much a record.
    constexpr double kStatisticsBytesPerRecord = 256;
    if (statistics)
        check_fits_in_memory({folder, 0, "runs"}, "the statistics of " + std::to_string(slots) + " records",
                             static_cast<double>(slots) * kStatisticsBytesPerRecord, "fewer runs per campaign");
}

std::unique_ptr<Checkpoint> open_campaign_checkpoint(const Campaign& campaign, const std::string& out, bool resume,
                                                     bool shard) {
    const std::string checkpoint_path = out + "/checkpoint.bin";
    if (resume && !std::filesystem::exists(checkpoint_path)) {
        // A finished folder: nothing to resume (a requeued job passes --resume every time).
        if (std::filesystem::exists(out + "/records.bin") &&
            std::filesystem::exists(out + (shard ? "/shard.json" : "/summary.json")))
            return nullptr;
        throw InputError({checkpoint_path, 0, "--resume"}, "no checkpoint to resume from");
    }
    const RecordCodec codec(campaign);
    const std::size_t slots = codec.layout().slots();
    std::error_code no_file;
    const std::uintmax_t written = resume ? std::filesystem::file_size(checkpoint_path, no_file) : 0;
    check_campaign_fits(out, slots, codec.length(), no_file ? 0 : written, !shard);
    prepare_output_folder(out);
    if (resume) remove_stale_temporaries(out);
    return std::make_unique<Checkpoint>(checkpoint_path, codec, resume);
}

}  // namespace isbs
