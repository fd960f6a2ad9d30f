#pragma once
// The one entry point of a campaign run (`isbs run`, `isbs.run_campaign`): a campaign
// into its output folder, all of it — the checkpoint opened or resumed
// (campaign_folder.h), the engine run (or, mode = "subset", the subset simulations),
// then a shard's records.bin and shard.json or the whole campaign's files
// (campaign_files.h), and checkpoint.bin renamed records.bin once finished (the name
// checkpoint.bin means "unfinished"). The front doors add only their arguments,
// printing, exit codes or exceptions. Bad input is an InputError before any work.

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "campaign.h"
#include "campaign_statistics.h"
#include "checkpoint.h"
#include "engine.h"
#include "shard.h"

namespace isbs {

/// The build a campaign's provenance names (the front door's version header).
struct BuildInfo {
    std::string version;
    std::string git_commit;
};

/// What fills a campaign's checkpoint: run_campaign (threads and lanes) unless the front
/// door gives another with the same contract (cli/ under mpirun: the MPI engine, which
/// this library does not link).
using EngineRunner = std::function<EngineResult(const Campaign&, Checkpoint&, const EngineOptions&)>;

/// What the front door learns once the checkpoint is open, before the first landing.
struct CampaignRunStart {
    bool started_afresh = false;  ///< resume found no checkpoint: the campaign starts from its first run
    long items_total = 0;         ///< (stratum, run) items of this run (a shard's only), all configurations
};

struct CampaignRunOptions {
    int threads = 1;
    int lane_width = 0;           ///< EngineOptions::lane_width
    bool resume = false;          ///< continue from out/checkpoint.bin (none: start afresh)
    std::optional<ShardSpec> shard;  ///< run only this shard's runs, for `isbs merge`
    /// Set (by a signal handler) to stop: the finished runs stay in the checkpoint.
    const std::atomic<bool>* interrupt = nullptr;
    /// Runs `work` (the landings, not the outputs) in the caller's scope: cli/ installs its
    /// signal handlers around it. Empty: runs it.
    std::function<void(const std::function<void()>& work)> around_landings;
    std::function<void(const CampaignRunStart&)> started;   ///< empty: nothing
    std::function<void(const EngineProgress&)> progress;    ///< EngineOptions::progress (not for subset runs)
    EngineRunner engine;  ///< empty: run_campaign
    BuildInfo build;
};

/// How a campaign run ended.
enum class CampaignRunEnd {
    criteria_hold,      ///< outputs written; every criterion holds
    criteria_fail,      ///< outputs written; a criterion fails
    interrupted,        ///< stopped by the interrupt flag: resumable (a subset run: to run again)
    nothing_to_resume,  ///< resume of a finished folder: nothing done
    shard_written,      ///< a shard's records.bin and shard.json written
};

struct CampaignRunResult {
    CampaignRunEnd end = CampaignRunEnd::criteria_hold;
    bool started_afresh = false;                     ///< resume found no checkpoint
    std::optional<CampaignStatistics> statistics{};  ///< when the outputs were written
    std::optional<ShardManifest> shard{};            ///< shard_written: which runs the shard holds
    double landings_wall_time_s = 0;                 ///< the engine's (or the subset simulations') wall time
};

/// out/<campaign name>, or for a shard out/<campaign name>/shard-K-of-N: where a run
/// goes when its front door names no folder.
std::string default_campaign_folder(const Campaign& campaign, const std::optional<ShardSpec>& shard);

/// The statistics' verdict as an end: criteria_hold or criteria_fail.
CampaignRunEnd verdict(const CampaignStatistics& statistics);

/// Runs `campaign` into `out` as above. A subset campaign takes no shard and no resume
/// (it keeps no checkpoint: each level grows from the last), is checked to fit in
/// memory first (check_subset_campaign_fits), and when interrupted removes `out` if it
/// created it and it is still empty. A sharded campaign takes no stopping rule.
CampaignRunResult run_campaign_into(const Campaign& campaign, const std::string& out,
                                    const CampaignRunOptions& options);

}  // namespace isbs
