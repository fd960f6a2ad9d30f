#include "campaign_run.h"

#include <chrono>
#include <filesystem>

#include "atomic_file.h"
#include "campaign_files.h"
#include "campaign_folder.h"
#include "input_error.h"
#include "landing_batch.h"
#include "provenance.h"
#include "record_layout.h"
#include "stopping_rule.h"
#include "subset_campaign.h"

namespace isbs {
namespace {

void run_landings(const CampaignRunOptions& options, const std::function<void()>& work) {
    if (options.around_landings) options.around_landings(work);
    else work();
}

/// mode = "subset": one subset simulation per configuration, seconds to minutes, so no
/// checkpoint or shards; its outputs are written at the end.
CampaignRunResult run_subset_into(const Campaign& campaign, const std::string& out, const CampaignRunOptions& options) {
    const char* refused = options.shard ? "--shard" : options.resume ? "--resume" : nullptr;
    if (refused)
        throw InputError({campaign.file, 0, refused},
                         "not for mode = \"subset\": a subset simulation runs in one process from its start (no "
                         "checkpoint, shards or ranks)");
    check_subset_campaign_fits(campaign);
    const bool folder_existed = std::filesystem::exists(out);
    const std::string started_utc = utc_now();
    const auto start = std::chrono::steady_clock::now();
    prepare_output_folder(out);
    if (options.started) options.started({});
    std::vector<SubsetOutcome> outcomes;
    bool interrupted = false;
    run_landings(options, [&] {
        try {
            outcomes = run_subset_campaign(campaign, {.threads = options.threads, .lane_width = options.lane_width,
                                                      .interrupt = options.interrupt});
        } catch (const BatchInterrupted&) {
            interrupted = true;
        }
    });
    if (interrupted) {
        std::error_code ignored;
        if (!folder_existed) std::filesystem::remove(out, ignored);  // removes it only while still empty
        return {.end = CampaignRunEnd::interrupted};
    }
    const double wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Provenance provenance = make_provenance(options.build.version, options.build.git_commit, options.threads,
                                                  started_utc, wall_time_s, false);
    CampaignStatistics statistics = write_subset_campaign_files(out, campaign, outcomes, provenance);
    const CampaignRunEnd end = verdict(statistics);
    return {.end = end, .statistics = std::move(statistics), .landings_wall_time_s = wall_time_s};
}

/// The (stratum, run) items of the progress units [begin, end), all configurations.
long items_within(const Campaign& campaign, long begin, long end) {
    const RecordLayout layout(campaign);
    long items = 0;
    for (int s = 0; s < layout.strata(); ++s) items += layout.runs_within(s, end) - layout.runs_within(s, begin);
    return items;
}

}  // namespace

std::string default_campaign_folder(const Campaign& campaign, const std::optional<ShardSpec>& shard) {
    const std::string folder = "out/" + campaign.name;
    return shard ? folder + "/shard-" + std::to_string(shard->index) + "-of-" + std::to_string(shard->count) : folder;
}

CampaignRunEnd verdict(const CampaignStatistics& statistics) {
    return statistics.all_criteria_hold ? CampaignRunEnd::criteria_hold : CampaignRunEnd::criteria_fail;
}

CampaignRunResult run_campaign_into(const Campaign& campaign, const std::string& out,
                                    const CampaignRunOptions& options) {
    if (campaign.in_mode<SubsetSettings>()) return run_subset_into(campaign, out, options);
    std::optional<ShardManifest> shard;
    if (options.shard) {
        shard = shard_manifest(campaign, *options.shard);
        if (campaign.target_half_width || campaign.max_wall_time_s)
            throw InputError({campaign.file, 0, "--shard"},
                             "a campaign with a stopping rule cannot be sharded (each shard would stop elsewhere)");
    }
    const CampaignCheckpoint opened = open_campaign_checkpoint(campaign, out, options.resume, shard.has_value());
    if (!opened.checkpoint) return {.end = CampaignRunEnd::nothing_to_resume};
    Checkpoint& checkpoint = *opened.checkpoint;

    EngineOptions engine;
    engine.threads = options.threads;
    engine.lane_width = options.lane_width;
    engine.interrupt = options.interrupt;
    engine.progress = options.progress;
    if (shard) {
        engine.run_begin = shard->run_begin;
        engine.run_end = shard->run_end;
    }
    engine.stop_after_block = stopping_rule(campaign, checkpoint);
    const long units_end = shard ? shard->run_end : campaign.runs;
    if (options.started)
        options.started({.started_afresh = opened.started_afresh,
                         .items_total = items_within(campaign, engine.run_begin, units_end)});

    const std::string started_utc = utc_now();
    EngineResult result;
    run_landings(options, [&] {
        result = options.engine ? options.engine(campaign, checkpoint, engine)
                                : run_campaign(campaign, checkpoint, engine);
    });
    if (result.interrupted) return {.end = CampaignRunEnd::interrupted, .started_afresh = opened.started_afresh};

    // A shard keeps its records and says which runs they are; `isbs merge` makes the outputs.
    const std::string records_path = out + "/records.bin";
    if (shard) {
        sync_rename(checkpoint.path(), records_path);
        shard->wall_time_s = result.wall_time_s;
        AtomicFile file(out + "/shard.json");
        file.stream() << manifest_json(*shard);
        file.commit();
        return {.end = CampaignRunEnd::shard_written, .started_afresh = opened.started_afresh, .shard = shard,
                .landings_wall_time_s = result.wall_time_s};
    }
    const Provenance provenance = make_provenance(options.build.version, options.build.git_commit, options.threads,
                                                  started_utc, result.wall_time_s, result.stopped_early);
    CampaignStatistics statistics = write_campaign_files(out, campaign, checkpoint, result.runs_done, provenance);
    // The finished records stay for `isbs report`; the checkpoint name means "unfinished".
    sync_rename(checkpoint.path(), records_path);
    const CampaignRunEnd end = verdict(statistics);
    return {.end = end, .started_afresh = opened.started_afresh, .statistics = std::move(statistics),
            .landings_wall_time_s = result.wall_time_s};
}

}  // namespace isbs
