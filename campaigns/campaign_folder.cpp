#include "campaign_folder.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "input_error.h"
#include "memory_budget.h"
#include "record_codec.h"

namespace isbs {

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

CampaignCheckpoint open_campaign_checkpoint(const Campaign& campaign, const std::string& out, bool resume, bool shard) {
    namespace fs = std::filesystem;
    const std::string checkpoint_path = out + "/checkpoint.bin";
    std::error_code no_file;
    const bool resuming = resume && fs::exists(fs::symlink_status(checkpoint_path, no_file));
    // A finished folder: nothing to resume (a requeued job passes --resume every time).
    if (resume && !resuming && fs::exists(out + "/records.bin", no_file) &&
        fs::exists(out + (shard ? "/shard.json" : "/summary.json"), no_file))
        return {};
    const OutputFolderUse use = resuming ? OutputFolderUse::resume : OutputFolderUse::fresh;
    check_output_folder(out, use);
    const RecordCodec codec(campaign);
    const std::size_t slots = codec.layout().slots();
    const std::uintmax_t written = resuming ? fs::file_size(checkpoint_path, no_file) : 0;
    check_campaign_fits(out, slots, codec.length(), no_file ? 0 : written, !shard);
    prepare_output_folder(out, use);
    return {std::make_unique<Checkpoint>(checkpoint_path, codec, resuming), resume && !resuming};
}

}  // namespace isbs
