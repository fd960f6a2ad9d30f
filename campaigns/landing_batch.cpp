#include "landing_batch.h"

#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <vector>

#include "batch_landing.h"

namespace isbs {
namespace {

/// What every thread shares: the runs, where their outcomes go, the next run to take.
struct BatchJob {
    std::span<const RunSpec> runs;
    std::span<RunOutcome> outcomes;
    double period_s;
    const std::atomic<bool>* interrupt;
    std::atomic<long> next{0};
};

/// One thread's lanes: each takes the next run of the batch and reports its outcome to the run's index.
class BatchQueue final : public LandingQueue {
public:
    BatchQueue(BatchJob& job, int width) : job_(job), lanes_(static_cast<std::size_t>(width)) {}

    bool next(int lane, QueuedLanding& landing) override {
        if (job_.interrupt && job_.interrupt->load()) return false;
        const long index = job_.next.fetch_add(1);
        if (index >= static_cast<long>(job_.runs.size())) return false;
        Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        slot.index = static_cast<std::size_t>(index);
        const RunSpec& run = job_.runs[slot.index];
        slot.run.start(run, run.configuration, job_.period_s);
        landing = {&slot.run.plant(), slot.run.hooks(), &slot.workspace, nullptr};
        return true;
    }

    void finished(int lane, const LandingResult& result) override {
        const Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        job_.outcomes[slot.index] = {result, slot.run.monitor_trip_time_s()};
    }

private:
    struct Lane {
        RunLanding run;
        LandingWorkspace workspace;
        std::size_t index = 0;
    };
    BatchJob& job_;
    std::vector<Lane> lanes_;
};

}  // namespace

void run_on_threads(int threads, const std::function<void()>& body, const std::function<void()>& stop_others) {
    std::exception_ptr failure;
    std::mutex failure_mutex;
#pragma omp parallel num_threads(threads)
    {
        try {
            body();
        } catch (...) {
            const std::lock_guard lock(failure_mutex);
            if (!failure) {
                failure = std::current_exception();
                stop_others();
            }
        }
    }
    if (failure) std::rethrow_exception(failure);
}

void run_landing_batch(std::span<const RunSpec> runs, const ControllerDesign& design, const IntegratorSettings& settings,
                       const LandingBatchOptions& options, std::span<RunOutcome> outcomes) {
    BatchJob job{runs, outcomes, design.nominal.controller.period_s, options.interrupt};
    const int width = options.lane_width > 0 ? options.lane_width : widest_lane_width();
    run_on_threads(
        options.threads,
        [&] {
            BatchQueue queue(job, width);
            run_landings(width, design, settings, queue);
        },
        [&] { job.next = std::numeric_limits<long>::max() / 2; });  // the other threads take no new run
    if (options.interrupt && options.interrupt->load()) throw BatchInterrupted();
}

}  // namespace isbs
