#include "engine.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>

#include "outcomes.h"
#include "record_reader.h"
#include "run.h"
#include "sampler.h"
#include "stop_distance_bound.h"

namespace isbs {
namespace {

/// What every worker shares: the records' layout and checks (strata, codec), the
/// controller design, the integrator settings and the sampler.
struct CampaignContext {
    const Campaign& campaign;
    RecordChecker records;
    const std::vector<Stratum>& strata;
    const RecordCodec& codec;
    ControllerDesign design;
    IntegratorSettings settings;
    RunSampler sampler;

    explicit CampaignContext(const Campaign& c)
        : campaign(c),
          records(c),
          strata(records.strata()),
          codec(records.codec()),
          design(design_controller(c.scenario.parameters)),
          settings(integrator_settings(c.scenario.parameters)),
          sampler(c) {}
};

/// One thread's reusable storage.
struct Worker {
    LandingWorkspace workspace;
    SampledRun sampled;
    RunRecord record;
    RunSpec twin_spec;
    std::vector<double> slots;
};

/// Fills `worker.record.twin` (STATISTICS.md "Twin"): the run itself when no fault
/// acts in its configuration; the no-fault stratum's run in stratified mode (read
/// back with the records); otherwise simulated when the run needs it.
void attach_twin(const CampaignContext& context, Worker& worker) {
    RunRecord& r = worker.record;
    TwinOutcome& twin = r.twin;
    twin = {};
    if (!has_active_fault(context.campaign, r)) {
        twin = {TwinSource::self, r.landing.status, r.landing.stop_distance_m, 0};
        return;
    }
    if (context.campaign.mode == CampaignMode::stratified) {
        twin.source = TwinSource::no_fault_stratum;
        return;
    }
    worker.twin_spec = worker.sampled.spec;
    worker.twin_spec.faults.clear();
    const double bound_m = stop_distance_lower_bound_m(prepare_plant(worker.twin_spec));
    if (!needs_simulated_twin(context.campaign, r, bound_m)) return;
    const RunOutcome outcome = simulate_run(worker.twin_spec, context.design, context.settings, worker.workspace);
    twin = {TwinSource::simulated, outcome.landing.status, outcome.landing.stop_distance_m,
            outcome.landing.integrator.accepted_steps};
}

/// Simulates (stratum, run) in configuration c into `record`.
void simulate_into(const CampaignContext& context, Worker& worker, int stratum, long run, int configuration,
                   TickObserver* observer) {
    worker.sampled.spec.configuration = context.campaign.configurations[static_cast<std::size_t>(configuration)];
    const RunOutcome outcome =
        simulate_run(worker.sampled.spec, context.design, context.settings, worker.workspace, observer);
    RunRecord& r = worker.record;
    r.run = run;
    r.stratum = stratum;
    r.configuration = configuration;
    r.weight = worker.sampled.weight;
    r.inputs = worker.sampled.inputs;
    r.faults = worker.sampled.faults;
    r.landing = outcome.landing;
    r.monitor_trip_time_s = outcome.monitor_trip_time_s;
    attach_twin(context, worker);
}

}  // namespace

std::size_t record_slot(const Campaign& campaign, int stratum, long run, int configuration) {
    const auto configurations = campaign.configurations.size();
    return (static_cast<std::size_t>(stratum) * static_cast<std::size_t>(campaign.runs) +
            static_cast<std::size_t>(run)) * configurations + static_cast<std::size_t>(configuration);
}

EngineResult run_campaign(const Campaign& campaign, Checkpoint& checkpoint, const EngineOptions& options) {
    const CampaignContext context(campaign);
    const auto strata_count = static_cast<long>(context.strata.size());
    const auto configurations = static_cast<int>(campaign.configurations.size());
    const std::size_t length = context.codec.length();
    const long begin = options.run_begin;
    const long end = options.run_end < 0 ? campaign.runs : options.run_end;
    const long block = options.block_runs > 0 ? options.block_runs : std::max(64L, (campaign.runs + 9) / 10);
    const long items_total = strata_count * (end - begin);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    // What a previous (interrupted) attempt already finished: only the written parts of
    // the checkpoint are read, so a fresh or barely started huge campaign starts at once.
    const auto written = checkpoint.written_slot_ranges();
    const std::size_t slots_per_item = static_cast<std::size_t>(configurations);
    RunRecord scratch;
    std::vector<double> item_slots(length * slots_per_item);
    const auto finished = [&](long item, RunRecord& record, std::span<double> buffer, long* item_overruns) {
        const std::size_t first = static_cast<std::size_t>(item) * slots_per_item;
        const bool any_written = std::any_of(written.begin(), written.end(), [&](const auto& range) {
            return first < range.second && first + slots_per_item > range.first;
        });
        if (!any_written) return false;
        checkpoint.read_many(first, slots_per_item, buffer);
        for (int c = 0; c < configurations; ++c) {
            const auto slot = buffer.subspan(static_cast<std::size_t>(c) * length, length);
            if (!context.records.read(slot, {checkpoint.path(), static_cast<int>(item / campaign.runs),
                                             item % campaign.runs, c},
                                      record))
                return false;
            if (item_overruns && is_overrun(campaign, record)) ++*item_overruns;
        }
        return true;
    };
    std::atomic<long> items_done{0}, overruns{0};
    long next_item = 0;  // ranges ascend; one item may straddle two
    for (const auto& [first_slot, last_slot] : written)
        for (long item = std::max(next_item, static_cast<long>(first_slot / slots_per_item));
             item < static_cast<long>((last_slot + slots_per_item - 1) / slots_per_item); next_item = ++item) {
            if (item % campaign.runs < begin || item % campaign.runs >= end) continue;
            long item_overruns = 0;
            if (finished(item, scratch, item_slots, &item_overruns)) {
                ++items_done;
                overruns += item_overruns;
            }
        }

    EngineResult result;
    std::exception_ptr failure;
    std::mutex failure_mutex;
    result.runs_done = begin;
    for (long first = begin; first < end; first += block) {
        const long last = std::min(first + block, end);
        const long block_items = strata_count * (last - first);
        std::atomic<long> next{0};
#pragma omp parallel num_threads(options.threads)
        {
            Worker worker;
            worker.slots.resize(length * static_cast<std::size_t>(configurations));
            for (;;) {
                if (options.interrupt && options.interrupt->load()) break;
                const long i = next.fetch_add(1);
                if (i >= block_items) break;
                const auto stratum = static_cast<int>(i / (last - first));
                const long run = first + i % (last - first);
                const long item = stratum * campaign.runs + run;
                if (!written.empty() && finished(item, worker.record, worker.slots, nullptr)) continue;
                try {
                    context.sampler.sample(context.strata[static_cast<std::size_t>(stratum)], run, worker.sampled);
                    long item_overruns = 0;
                    for (int c = 0; c < configurations; ++c) {
                        simulate_into(context, worker, stratum, run, c, nullptr);
                        item_overruns += is_overrun(campaign, worker.record) ? 1 : 0;
                        context.codec.encode(worker.record,
                                             std::span(worker.slots).subspan(static_cast<std::size_t>(c) * length, length));
                    }
                    checkpoint.write(record_slot(campaign, stratum, run, 0), worker.slots);
                    overruns += item_overruns;
                    const long done = ++items_done;
                    if (options.progress) options.progress({done, items_total, overruns.load(), elapsed()});
                } catch (...) {
                    const std::lock_guard lock(failure_mutex);
                    if (!failure) failure = std::current_exception();
                    break;
                }
            }
        }
        if (failure) std::rethrow_exception(failure);
        if (options.interrupt && options.interrupt->load()) {
            result.interrupted = true;
            break;
        }
        result.runs_done = last;
        if (last < end && options.stop_after_block && options.stop_after_block(last)) {
            result.stopped_early = true;
            break;
        }
    }
    result.wall_time_s = elapsed();
    return result;
}

Parameters run_plant(const Campaign& campaign, int stratum, long run) {
    const std::vector<Stratum> strata = campaign_strata(campaign);
    SampledRun sampled;
    RunSampler(campaign).sample(strata[static_cast<std::size_t>(stratum)], run, sampled);
    return prepare_plant(sampled.spec);
}

RunRecord replay_run(const Campaign& campaign, int stratum, long run, int configuration, TickObserver* observer) {
    const CampaignContext context(campaign);
    Worker worker;
    context.sampler.sample(context.strata[static_cast<std::size_t>(stratum)], run, worker.sampled);
    simulate_into(context, worker, stratum, run, configuration, observer);
    if (worker.record.twin.source != TwinSource::no_fault_stratum) return worker.record;
    RunRecord record = worker.record;
    const RunRecord twin = replay_run(campaign, 0, run, configuration);
    record.twin = {TwinSource::no_fault_stratum, twin.landing.status, twin.landing.stop_distance_m, 0};
    return record;
}

}  // namespace isbs
