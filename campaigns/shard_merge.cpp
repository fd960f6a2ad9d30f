#include "shard_merge.h"

#include <filesystem>
#include <memory>

#include "atomic_file.h"
#include "checkpoint.h"
#include "input_error.h"
#include "output_folder.h"
#include "record_reader.h"
#include "run_record.h"

namespace isbs {
namespace {

/// Shard `dir`'s records.bin, every record of its runs checked. Its shard.json says the
/// shard finished, so a records.bin that is missing, damaged, truncated or another
/// shard's cannot be resumed: InputError naming the file and the record, and giving
/// the command that re-runs the shard into a new folder.
std::unique_ptr<Checkpoint> checked_shard_records(const RecordChecker& checker, const Campaign& campaign,
                                                  const std::string& dir, const ShardManifest& manifest) {
    const std::string file = dir + "/records.bin";
    const std::string advice = "; the shard is finished, so --resume has nothing to do: re-run it from its start into "
                               "a new folder and merge that one instead: " +
                               shard_rerun_command(campaign.file, manifest, dir);
    if (!std::filesystem::exists(file))
        throw InputError({file, 0, ""}, "missing from a finished shard (its shard.json is there)" + advice);
    try {
        auto records = std::make_unique<Checkpoint>(file, checker.codec(), true);
        const RecordLayout& layout = checker.layout();
        std::vector<double> slot(checker.codec().length());
        RunRecord scratch;
        for (int s = 0; s < layout.strata(); ++s)
            for (long run = layout.runs_within(s, manifest.run_begin); run < layout.runs_within(s, manifest.run_end); ++run)
                for (int c = 0; c < static_cast<int>(layout.configurations()); ++c) {
                    records->read(layout.slot(s, run, c), slot);
                    if (!checker.read(slot, {file, s, run, c}, scratch))
                        throw InputError({file, 0, ""},
                                         "damaged: it lacks run " + std::to_string(run) + " of stratum " +
                                             checker.strata()[static_cast<std::size_t>(s)].label +
                                             " (no end-of-record marker: the file was truncated or overwritten, or "
                                             "is another shard's)");
                }
        return records;
    } catch (const InputError& error) {
        throw InputError(error.where(), error.message() + advice);
    }
}

}  // namespace

void merge_shard_records(const Campaign& campaign, const std::vector<std::pair<std::string, ShardManifest>>& shards,
                         const std::string& out) {
    check_shard_cover(campaign, shards);
    const RecordChecker checker(campaign);
    const RecordCodec& codec = checker.codec();
    const RecordLayout& layout = checker.layout();
    const std::size_t configurations = campaign.configurations.size();
    // Every shard's every record is checked before anything is written.
    std::vector<std::unique_ptr<Checkpoint>> sources;
    for (const auto& [dir, manifest] : shards) sources.push_back(checked_shard_records(checker, campaign, dir, manifest));
    prepare_output_folder(out);
    const std::string records_path = out + "/records.bin";
    try {
        Checkpoint merged(records_path + ".partial", codec, false);
        for (std::size_t k = 0; k < shards.size(); ++k) {
            const ShardManifest& manifest = shards[k].second;
            std::vector<double> block;
            for (int s = 0; s < layout.strata(); ++s) {
                const long begin = layout.runs_within(s, manifest.run_begin);
                const auto runs = static_cast<std::size_t>(layout.runs_within(s, manifest.run_end) - begin);
                block.resize(runs * configurations * codec.length());
                const std::size_t first = layout.slot(s, begin, 0);
                sources[k]->read_many(first, runs * configurations, block);
                merged.write(first, block);
            }
        }
    } catch (...) {
        std::filesystem::remove(records_path + ".partial");
        throw;
    }
    sync_rename(records_path + ".partial", records_path);
}

}  // namespace isbs
