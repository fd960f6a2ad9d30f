// `isbs run FILE`: a campaign, in parallel, checkpointed, resumable (reports/campaign_run.h
// does the run); exits 0 when every criterion holds, 1 when one fails, 130 when interrupted.

#include <csignal>
#include <iostream>
#include <memory>
#include <optional>

#include "batch_landing.h"
#include "campaign_file.h"
#include "campaign_plan.h"
#include "campaign_run.h"
#include "campaign_summary.h"
#include "command_options.h"
#include "commands.h"
#include "input_error.h"
#include "interrupt_handlers.h"
#include "progress.h"
#include "version.h"
#ifdef ISBS_WITH_MPI
#include "mpi_engine.h"
#endif

namespace isbs::cli {
namespace {

struct RunOptions {
    std::string file;
    std::string out;
    std::string shard;
    bool sharded = false;     ///< --shard given (even as '')
    int threads = 0;
    int lanes = widest_lane_width();
    bool resume = false;
};

#ifdef ISBS_WITH_MPI
/// Under mpirun: the refusals, and the ranks other than 0, which work for rank 0 until it
/// stops them (mpirun forwards Ctrl-C to every rank; rank 0 alone decides what stops).
/// True when this process was such a worker.
bool worked_for_rank_0(const Campaign& campaign, const CampaignRunOptions& run) {
    if (mpi_size() <= 1) return false;
    if (campaign.in_mode<SubsetSettings>())
        throw InputError({campaign.file, 0, "mpirun"},
                         "not for mode = \"subset\": a subset simulation runs in one process from its start (no "
                         "checkpoint, shards or ranks)");
    if (run.shard || campaign.target_half_width || campaign.max_wall_time_s)
        throw InputError({campaign.file, 0, "mpirun"}, "under MPI a campaign takes no --shard and no stopping rule");
    if (mpi_rank() == 0) return false;
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    run_campaign_mpi(campaign, nullptr, run.threads, run.lane_width, nullptr);
    return true;
}
#endif

int run_run(const RunOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    CampaignRunOptions run;
    run.threads = threads_or_all_cores(options.threads);
    run.lane_width = options.lanes;
    run.resume = options.resume;
    if (options.sharded) run.shard = parse_shard(options.shard);
    run.interrupt = &interrupt_requested();
    run.build = {ISBS_VERSION, ISBS_GIT_COMMIT};
#ifdef ISBS_WITH_MPI
    if (worked_for_rank_0(campaign, run)) return 0;
    if (mpi_size() > 1)
        run.engine = [](const Campaign& c, Checkpoint& checkpoint, const EngineOptions& engine) {
            return run_campaign_mpi(c, &checkpoint, engine.threads, engine.lane_width, engine.interrupt);
        };
#endif
    const std::string out = !options.out.empty() ? options.out : default_campaign_folder(campaign, run.shard);
    run.around_landings = [](const std::function<void()>& work) {
        const InterruptHandlers handlers;
        work();
    };
    std::optional<ProgressReporter> progress;
    run.started = [&](const CampaignRunStart& start) {
        if (start.started_afresh) std::cerr << "isbs: no checkpoint in " << out << ": starting the campaign afresh\n";
        if (campaign.in_mode<SubsetSettings>()) {
            std::cerr << subset_plan_line(campaign) << "\n";
            return;
        }
        std::cerr << plan_line(campaign, plan_campaign(campaign)) << "\n";
        progress.emplace(start.items_total);
    };
    run.progress = [&](const EngineProgress& p) { progress->update(p); };

    const CampaignRunResult result = run_campaign_into(campaign, out, run);
    switch (result.end) {
    case CampaignRunEnd::nothing_to_resume:
        std::cout << "isbs: " << out << " is finished; nothing to resume\n";
        return 0;
    case CampaignRunEnd::interrupted:
        if (campaign.in_mode<SubsetSettings>())
            std::cerr << "\nisbs: interrupted; a subset campaign keeps no checkpoint (each level grows from the "
                         "last): run it again with isbs run " << options.file << "\n";
        else
            std::cerr << "\nisbs: interrupted; finished runs are kept in " << out << "/checkpoint.bin"
                      << "; continue with: isbs run " << options.file
                      << (run.shard ? " --shard " + options.shard : "") << " --out " << out << " --resume\n";
        return 130;
    case CampaignRunEnd::shard_written: {
        progress->finish(result.landings_wall_time_s);
        const ShardManifest& shard = *result.shard;
        std::cout << "shard " << shard.shard.index << "/" << shard.shard.count << " of " << campaign.name
                  << ": runs " << shard.run_begin << "-" << shard.run_end - 1 << " in " << out << "\n";
        return 0;
    }
    case CampaignRunEnd::criteria_hold:
    case CampaignRunEnd::criteria_fail:
        if (progress) progress->finish(result.landings_wall_time_s);
        return print_campaign_summary(campaign, *result.statistics, out);
    }
    return 0;
}

}  // namespace

Command add_run(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    app.add_option("file", options->file, "campaign file (TOML; see campaigns/README.md)")->required();
    app.add_option("--out", options->out,
                   "output folder (default: out/<campaign name>/); not a symbolic link, and an existing one holds "
                   "only files isbs writes (campaigns/README.md, The output folder)");
    add_threads_option(app, options->threads);
    add_lanes_option(app, options->lanes);
    app.add_flag("--resume", options->resume,
                 "continue an interrupted campaign from its checkpoint (with none, start afresh)");
    app.add_option("--shard", options->shard,
                   "run only shard K of N (K = 1 … N: runs floor((K-1) runs/N) … floor(K runs/N) - 1); "
                   "combine the shards with `isbs merge`")
        ->each([options](const std::string&) { options->sharded = true; });
    return [options] { return run_run(*options); };
}

}  // namespace isbs::cli
