// `isbs merge DIR_1 … DIR_N --out DIR`: the shards of one campaign into the outputs a
// single process would have written (byte-identical outside provenance).

#include <chrono>
#include <filesystem>
#include <memory>

#include "atomic_file.h"
#include "campaign_file.h"
#include "campaign_folder.h"
#include "campaign_outputs.h"
#include "checkpoint.h"
#include "command_options.h"
#include "commands.h"
#include "engine.h"
#include "record_reader.h"
#include "input_error.h"
#include "provenance.h"
#include "run_record.h"
#include "shard.h"
#include "version.h"

namespace isbs::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> shards;
    std::string out;
    std::string campaign;
};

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

int run_merge(const MergeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const std::string started_utc = utc_now();
    std::vector<std::pair<std::string, ShardManifest>> shards;
    for (const std::string& dir : options.shards) shards.emplace_back(dir, read_shard_folder(dir));
    const Campaign campaign = load_campaign(options.campaign.empty() ? shards.front().second.campaign_file
                                                                     : options.campaign);
    require_recorded_runs(campaign, "isbs merge");
    check_shard_cover(campaign, shards);

    const RecordChecker checker(campaign);
    const RecordCodec& codec = checker.codec();
    const auto strata = static_cast<int>(checker.strata().size());
    const std::size_t configurations = campaign.configurations.size();
    const RecordLayout& layout = checker.layout();
    // Every shard's every record is checked before anything is written.
    std::vector<std::unique_ptr<Checkpoint>> sources;
    for (const auto& [dir, manifest] : shards) sources.push_back(checked_shard_records(checker, campaign, dir, manifest));
    prepare_output_folder(options.out);
    const std::string records_path = options.out + "/records.bin";
    try {
        Checkpoint merged(records_path + ".partial", codec, false);
        for (std::size_t k = 0; k < shards.size(); ++k) {
            const ShardManifest& manifest = shards[k].second;
            std::vector<double> block;
            for (int s = 0; s < strata; ++s) {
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
    const Checkpoint records(records_path, codec, true);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Provenance provenance = make_provenance(ISBS_VERSION, ISBS_GIT_COMMIT, 0, started_utc, wall_s, false);
    provenance.shards = static_cast<int>(shards.size());
    provenance.shards_wall_time_s = 0.0;
    for (const auto& [dir, manifest] : shards)
        provenance.shards_wall_time_s =
            provenance.shards_wall_time_s && manifest.wall_time_s ? std::optional(*provenance.shards_wall_time_s + *manifest.wall_time_s)
                                                                  : std::nullopt;
    return write_campaign_outputs(options.out, campaign, records, campaign.runs, provenance);
}

}  // namespace

Command add_merge(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    app.add_option("shards", options->shards, "the shards' output folders (from isbs run --shard K/N)")->required();
    app.add_option("--out", options->out,
                   "the merged output folder; not a symbolic link, and an existing one holds only files isbs writes")
        ->required();
    app.add_option("--campaign", options->campaign, "the campaign file (default: the one the shards name)");
    return [options] { return run_merge(*options); };
}

}  // namespace isbs::cli
