// `isbs run FILE`: a campaign, in parallel, checkpointed, resumable; writes runs.csv
// and summary.json and exits 0 when every criterion holds, 1 when one fails.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "atomic_file.h"
#include "batch_landing.h"
#include "campaign_file.h"
#include "campaign_folder.h"
#include "campaign_outputs.h"
#include "campaign_plan.h"
#include "checkpoint.h"
#include "command_options.h"
#include "commands.h"
#include "engine.h"
#include "input_error.h"
#include "interrupt_handlers.h"
#include "progress.h"
#include "provenance.h"
#include "record_layout.h"
#include "shard.h"
#include "stopping_rule.h"
#include "subset_campaign.h"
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

/// --threads, or every core.
int thread_count(const RunOptions& options) {
    return options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// A subset campaign (mode = "subset"): one subset simulation per configuration, seconds
/// to minutes, so no checkpoint, shards or MPI ranks; its outputs are written at the end.
int run_subset(const Campaign& campaign, const RunOptions& options, int threads) {
    const char* refused = options.sharded ? "--shard" : options.resume ? "--resume" : nullptr;
#ifdef ISBS_WITH_MPI
    if (!refused && mpi_size() > 1) refused = "mpirun";
#endif
    if (refused)
        throw InputError({campaign.file, 0, refused},
                         "not for mode = \"subset\": a subset simulation runs in one process from its start (no "
                         "checkpoint, shards or ranks)");
    check_subset_campaign_fits(campaign);
    const std::string out = !options.out.empty() ? options.out : "out/" + campaign.name;
    const bool folder_existed = std::filesystem::exists(out);
    std::vector<SubsetOutcome> outcomes;
    const std::string started_utc = utc_now();
    const auto start = std::chrono::steady_clock::now();
    {
        const InterruptHandlers handlers;
        prepare_output_folder(out);
        std::cerr << subset_plan_line(campaign) << "\n";
        try {
            outcomes = run_subset_campaign(campaign, {.threads = threads, .lane_width = options.lanes,
                                                      .interrupt = &interrupt_requested()});
        } catch (const BatchInterrupted&) {
            std::error_code ignored;
            if (!folder_existed) std::filesystem::remove(out, ignored);  // removes it only while still empty
            std::cerr << "\nisbs: interrupted; a subset campaign keeps no checkpoint (each level grows from the "
                         "last): run it again with isbs run " << options.file << "\n";
            return 130;
        }
    }
    const double wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Provenance provenance =
        make_provenance(ISBS_VERSION, ISBS_GIT_COMMIT, threads, started_utc, wall_time_s, false);
    return write_subset_campaign_outputs(out, campaign, outcomes, provenance);
}

int run_run(const RunOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    if (campaign.mode == CampaignMode::subset) return run_subset(campaign, options, thread_count(options));
    std::optional<ShardManifest> shard;
    if (options.sharded) {
        shard = shard_manifest(campaign, parse_shard(options.shard));
        if (campaign.target_half_width || campaign.max_wall_time_s)
            throw InputError({campaign.file, 0, "--shard"},
                             "a campaign with a stopping rule cannot be sharded (each shard would stop elsewhere)");
    }
    const std::string out = !options.out.empty() ? options.out
                            : shard ? "out/" + campaign.name + "/shard-" + std::to_string(shard->shard.index) + "-of-" +
                                          std::to_string(shard->shard.count)
                                    : "out/" + campaign.name;
    const int threads = thread_count(options);
#ifdef ISBS_WITH_MPI
    const bool distributed = mpi_size() > 1;
    if (distributed && (shard || campaign.target_half_width || campaign.max_wall_time_s))
        throw InputError({campaign.file, 0, "mpirun"}, "under MPI a campaign takes no --shard and no stopping rule");
    if (distributed && mpi_rank() != 0) {
        // mpirun forwards Ctrl-C to every rank; rank 0 alone decides what stops.
        std::signal(SIGINT, SIG_IGN);
        std::signal(SIGTERM, SIG_IGN);
        run_campaign_mpi(campaign, nullptr, threads, options.lanes, nullptr);
        return 0;
    }
#endif
    const std::string checkpoint_path = out + "/checkpoint.bin";
    const CampaignCheckpoint opened = open_campaign_checkpoint(campaign, out, options.resume, shard.has_value());
    if (!opened.checkpoint) {
        std::cout << "isbs: " << out << " is finished; nothing to resume\n";
        return 0;
    }
    if (opened.started_afresh) std::cerr << "isbs: no checkpoint in " << out << ": starting the campaign afresh\n";
    const std::unique_ptr<Checkpoint>& checkpoint = opened.checkpoint;
    const RecordLayout layout(campaign);

    long items_total = 0;
    for (int s = 0; s < layout.strata(); ++s)
        items_total += shard ? layout.runs_within(s, shard->run_end) - layout.runs_within(s, shard->run_begin)
                             : layout.runs(s);
    std::cerr << plan_line(campaign, plan_campaign(campaign)) << "\n";
    ProgressReporter progress(items_total);
    EngineOptions engine;
    engine.threads = threads;
    engine.lane_width = options.lanes;
    engine.interrupt = &interrupt_requested();
    engine.progress = [&](const EngineProgress& p) { progress.update(p); };
    if (shard) {
        engine.run_begin = shard->run_begin;
        engine.run_end = shard->run_end;
    }
    engine.stop_after_block = stopping_rule(campaign, *checkpoint);

    const std::string started_utc = utc_now();
    const EngineResult result = [&] {
        const InterruptHandlers handlers;
#ifdef ISBS_WITH_MPI
        if (distributed)
            return run_campaign_mpi(campaign, checkpoint.get(), threads, options.lanes, &interrupt_requested());
#endif
        return run_campaign(campaign, *checkpoint, engine);
    }();
    if (result.interrupted) {
        std::cerr << "\nisbs: interrupted; finished runs are kept in " << checkpoint_path
                  << "; continue with: isbs run " << options.file << (shard ? " --shard " + options.shard : "")
                  << " --out " << out << " --resume\n";
        return 130;
    }
    progress.finish(result.wall_time_s);

    // A shard keeps its records and says which runs they are; `isbs merge` makes the outputs.
    if (shard) {
        sync_rename(checkpoint_path, out + "/records.bin");
        shard->wall_time_s = result.wall_time_s;
        AtomicFile file(out + "/shard.json");
        file.stream() << manifest_json(*shard);
        file.commit();
        std::cout << "shard " << shard->shard.index << "/" << shard->shard.count << " of " << campaign.name << ": runs "
                  << shard->run_begin << "-" << shard->run_end - 1 << " in " << out << "\n";
        return 0;
    }
    const Provenance provenance = make_provenance(ISBS_VERSION, ISBS_GIT_COMMIT, threads, started_utc,
                                                  result.wall_time_s, result.stopped_early);
    const int code = write_campaign_outputs(out, campaign, *checkpoint, result.runs_done, provenance);
    // The finished records stay for `isbs report`; the checkpoint name means "unfinished".
    sync_rename(checkpoint_path, out + "/records.bin");
    return code;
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
