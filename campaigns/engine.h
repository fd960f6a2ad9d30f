#pragma once
// The Monte Carlo engine: runs every (stratum, run) of a campaign in every
// configuration on OpenMP threads (dynamic, item by item), writes each finished
// run to the record store at once, and proceeds in blocks of runs so that stopping
// rules and interruptions act between blocks. Results never depend on the thread
// count: each run is a pure function of its index, stored at its own slot.

#include <atomic>
#include <functional>
#include <string>

#include "campaign.h"
#include "outcomes.h"
#include "record_store.h"
#include "run_record.h"
#include "strata.h"
#include "tick_observer.h"

namespace isbs {

struct EngineProgress {
    long items_done;       ///< (stratum, run) items finished, all configurations
    long items_total;
    long overruns;         ///< overrun events so far (all configurations)
    double elapsed_s;
};

struct EngineOptions {
    int threads = 1;
    /// Landings integrated at once per thread in SIMD lanes (batch_landing.h); 0: the widest
    /// this CPU runs. The records are the same bits at every width.
    int lane_width = 0;
    /// Set (by a signal handler) to stop: runs in flight finish, nothing new starts.
    const std::atomic<bool>* interrupt = nullptr;
    /// Called after each finished item, from any worker thread (must be thread-safe).
    std::function<void(const EngineProgress&)> progress;
    /// Called after each block with the progress units done so far; true stops the campaign there.
    std::function<bool(long runs_done)> stop_after_block;
    /// Units per block; 0: about a tenth of the campaign, at least 64, with a stopping rule,
    /// else the whole range.
    long block_runs = 0;
    /// The progress units to do (record_layout.h): [run_begin, run_end) (a shard); run_end
    /// < 0 means campaign.runs. With equal runs per stratum a unit is a run of every stratum.
    long run_begin = 0;
    long run_end = -1;
    /// A stratum holding a fault that is inert in a configuration (fault_acts_in) takes its
    /// landings there from the stratum without that fault (source_strata), not simulating
    /// them again; false simulates every one (the records are the same bits).
    bool reuse_inert = true;
};

struct EngineResult {
    long runs_done = 0;    ///< progress units [run_begin, runs_done) are done
    long landings = 0;     ///< landings integrated (twins included; reused ones not)
    bool interrupted = false;
    bool stopped_early = false;
    double wall_time_s = 0;
};

/// Runs the campaign's missing runs of [run_begin, run_end) into `store` (a checkpoint
/// created or resumed by the caller, or a block held in memory).
EngineResult run_campaign(const Campaign& campaign, RecordStore& store, const EngineOptions& options);

/// The true plant of (stratum, run): its sampled inputs, runway and latent faults (what
/// a trace of the run is evaluated on).
Parameters run_plant(const Campaign& campaign, int stratum, long run);

/// Re-runs one (stratum, run) in one configuration: the record a campaign stores for it,
/// with its twin as the records are read back (stratified: the no-fault stratum's run, re-run too).
RunRecord replay_run(const Campaign& campaign, int stratum, long run, int configuration,
                     TickObserver* observer = nullptr);

}  // namespace isbs
