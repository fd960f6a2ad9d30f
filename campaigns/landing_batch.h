#pragma once
// A batch of runs on OpenMP threads, each thread integrating its landings in SIMD lanes
// (batch_landing.h): threads take the next run not yet taken, and each outcome goes to
// its run's index, so the outcomes are the same bits at every thread count and lane width.

#include <atomic>
#include <functional>
#include <span>
#include <stdexcept>

#include "run.h"

namespace isbs {

struct LandingBatchOptions {
    int threads = 1;
    int lane_width = 0;  ///< 0: the widest this CPU runs
    /// Once set (Ctrl-C, SIGTERM), no run of a batch starts: the batch throws BatchInterrupted.
    const std::atomic<bool>* interrupt = nullptr;
};

/// A batch stopped by LandingBatchOptions::interrupt before all its runs were done.
struct BatchInterrupted : std::runtime_error {
    BatchInterrupted() : std::runtime_error("interrupted") {}
};

/// Runs `body` on `threads` OpenMP threads (each its own queue of landings). When one
/// throws, `stop_others` is called once, under a lock, to make the others take no new
/// work, and the first exception is rethrown once every thread has stopped.
void run_on_threads(int threads, const std::function<void()>& body, const std::function<void()>& stop_others);

/// outcomes[i] = simulate_run(runs[i]) (each in its own configuration); `outcomes` has
/// runs.size() elements. An exception of any thread is rethrown once all have stopped;
/// BatchInterrupted once the interrupt flag stopped the batch (the landings in flight finish).
void run_landing_batch(std::span<const RunSpec> runs, const ControllerDesign& design, const IntegratorSettings& settings,
                       const LandingBatchOptions& options, std::span<RunOutcome> outcomes);

}  // namespace isbs
