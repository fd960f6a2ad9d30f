#include "engine.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <functional>
#include <limits>

#include "batch_landing.h"
#include "landing_batch.h"
#include "outcomes.h"
#include "record_layout.h"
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
    const RecordLayout& layout;
    ControllerDesign design;
    IntegratorSettings settings;
    RunSampler sampler;
    /// Per configuration, per stratum: the stratum whose landings it has there (source_strata).
    std::vector<std::vector<int>> sources;
    bool reuse_inert;

    CampaignContext(const Campaign& c, bool reuse)
        : campaign(c),
          records(c),
          strata(records.strata()),
          codec(records.codec()),
          layout(records.layout()),
          design(design_controller(c.scenario.parameters)),
          settings(integrator_settings(c.scenario.parameters)),
          sampler(c),
          reuse_inert(reuse) {
        for (const Configuration configuration : c.configurations)
            sources.push_back(source_strata(c, strata, configuration));
    }

    /// The stratum whose record (same run, same configuration) is this one's landing,
    /// when it is not simulated: its inert faults removed, and that run within the
    /// engine's range (`first_units`: where the range begins), so already in the
    /// store or done in the same block. −1: simulate it.
    int reused_source(int stratum, long run, int configuration, long first_units) const {
        const int source = sources[static_cast<std::size_t>(configuration)][static_cast<std::size_t>(stratum)];
        if (!reuse_inert || source == stratum || run < layout.runs_within(source, first_units)) return -1;
        return source;
    }
};

/// The twin's run: the sampled run without its faults, in `configuration`.
void twin_spec_of(const CampaignContext& context, const SampledRun& sampled, int configuration, RunSpec& twin_spec) {
    twin_spec = sampled.spec;
    twin_spec.configuration = context.campaign.configurations[static_cast<std::size_t>(configuration)];
    twin_spec.faults.clear();
}

/// Sets `r.twin` (docs/faults.md, "Twins and attributable outcomes") where no simulation is needed: the run itself
/// when no fault acts in its configuration, the no-fault stratum's run in stratified
/// mode (read back with the records), or nothing when the run does not need one. True
/// when the twin must be simulated: `twin_spec` is then its run (twin_spec_of).
bool twin_needs_simulation(const CampaignContext& context, const SampledRun& sampled, RunRecord& r,
                           RunSpec& twin_spec) {
    TwinOutcome& twin = r.twin;
    twin = {};
    if (!has_active_fault(context.campaign, r)) {
        twin = {TwinSource::self, r.landing.status, r.landing.stop_distance_m, 0};
        return false;
    }
    if (context.campaign.in_mode<StratifiedSettings>()) {
        twin.source = TwinSource::no_fault_stratum;
        return false;
    }
    twin_spec_of(context, sampled, r.configuration, twin_spec);
    return needs_simulated_twin(context.campaign, r, stop_distance_lower_bound_m(prepare_plant(twin_spec)));
}

void set_simulated_twin(RunRecord& r, const LandingResult& twin) {
    r.twin = {TwinSource::simulated, twin.status, twin.stop_distance_m, twin.integrator.accepted_steps};
}

/// The record of (stratum, run) in configuration c from its sampled inputs and its
/// landing, its twin not yet set.
void fill_record(const SampledRun& sampled, int stratum, long run, int configuration, const RunOutcome& outcome,
                 RunRecord& r) {
    r.run = run;
    r.stratum = stratum;
    r.configuration = configuration;
    r.weight = sampled.weight;
    r.inputs = sampled.inputs;
    r.faults = sampled.faults;
    r.landing = outcome.landing;
    r.monitor_trip_time_s = outcome.monitor_trip_time_s;
}

/// What the threads of one block share: the items to do, the record store, the counts.
struct BlockWork {
    const CampaignContext& context;
    RecordStore& store;
    const EngineOptions& options;
    long first, last;                    ///< progress units [first, last) (record_layout.h)
    long range_first;                    ///< where the engine's range begins, in units
    std::vector<long> block_items{};     ///< items of strata [0, s] in the block, cumulative
    std::atomic<long> next{0};           ///< the next item index in the block
    std::atomic<long> landings{0};       ///< landings integrated (twins included)
    std::atomic<long>& items_done;
    std::atomic<long>& overruns;
    long items_total;
    /// True when the simulated records of (stratum, run) were finished by an earlier attempt
    /// (`record` and `buffer`, of the item's records' length, are scratch).
    std::function<bool(int stratum, long run, RunRecord& record, std::span<double> buffer)> already_done{};
    std::function<double()> elapsed;

    /// The (stratum, run) of the block's i-th item.
    std::pair<int, long> item(long i) const {
        const auto s = static_cast<int>(std::upper_bound(block_items.begin(), block_items.end(), i) - block_items.begin());
        const long before = s == 0 ? 0 : block_items[static_cast<std::size_t>(s) - 1];
        return {s, context.layout.runs_within(s, first) + i - before};
    }
    bool simulated(int stratum, long run, int configuration) const {
        return context.reused_source(stratum, run, configuration, range_first) < 0;
    }
};

/// One thread's landings of a block, fed to its lanes (batch_landing.h): items are
/// taken from the block in turn and each configuration of an item is one landing, and
/// a run that needs a simulated twin queues the twin as one more landing, ahead of new
/// items; an item's records go to the store together once all are done.
class WorkerQueue final : public LandingQueue {
public:
    WorkerQueue(BlockWork& work, int width)
        : work_(work),
          campaign_(work.context.campaign),
          configurations_(static_cast<int>(campaign_.configurations.size())),
          items_(static_cast<std::size_t>(width) + 1),
          lanes_(static_cast<std::size_t>(width)) {
        const std::size_t item_length = work.context.codec.length() * static_cast<std::size_t>(configurations_);
        for (ItemSlot& item : items_) {
            item.slots.resize(item_length);
            item.records.resize(static_cast<std::size_t>(configurations_));
            item.simulated.resize(static_cast<std::size_t>(configurations_));
        }
        twins_waiting_.reserve(items_.size() * static_cast<std::size_t>(configurations_));
        if (work.already_done) resume_buffer_.resize(item_length);
    }

    long landings() const { return landings_; }

    bool next(int lane, QueuedLanding& landing) override {
        LaneSlot& slot = lanes_[static_cast<std::size_t>(lane)];
        const double period_s = work_.context.design.nominal.controller.period_s;
        if (!twins_waiting_.empty()) {
            const auto [item, configuration] = twins_waiting_.back();
            twins_waiting_.pop_back();
            slot.item = item;
            slot.configuration = configuration;
            slot.twin = true;
            twin_spec_of(work_.context, items_[static_cast<std::size_t>(item)].sampled, configuration, slot.twin_spec);
            slot.run.start(slot.twin_spec, slot.twin_spec.configuration, period_s);
        } else {
            if (current_ < 0 || next_configuration_ == configurations_) {
                current_ = take_item();
                next_configuration_ = 0;
                if (current_ < 0) return false;
            }
            ItemSlot& item = items_[static_cast<std::size_t>(current_)];
            while (!item.simulated[static_cast<std::size_t>(next_configuration_)]) ++next_configuration_;
            slot.item = current_;
            slot.configuration = next_configuration_++;
            while (next_configuration_ < configurations_ && !item.simulated[static_cast<std::size_t>(next_configuration_)])
                ++next_configuration_;
            slot.twin = false;
            slot.run.start(items_[static_cast<std::size_t>(current_)].sampled.spec,
                           campaign_.configurations[static_cast<std::size_t>(slot.configuration)], period_s);
        }
        landing = {&slot.run.plant(), slot.run.hooks(), &slot.workspace, nullptr};
        return true;
    }

    void finished(int lane, const LandingResult& result) override {
        ++landings_;
        LaneSlot& slot = lanes_[static_cast<std::size_t>(lane)];
        ItemSlot& item = items_[static_cast<std::size_t>(slot.item)];
        RunRecord& record = item.records[static_cast<std::size_t>(slot.configuration)];
        if (slot.twin) {
            set_simulated_twin(record, result);
        } else {
            fill_record(item.sampled, item.stratum, item.run, slot.configuration,
                        RunOutcome{result, slot.run.monitor_trip_time_s()}, record);
            if (twin_needs_simulation(work_.context, item.sampled, record, slot.twin_spec)) {
                twins_waiting_.emplace_back(slot.item, slot.configuration);
                return;
            }
        }
        finish_record(item, slot.configuration);
    }

private:
    struct ItemSlot {
        SampledRun sampled;
        int stratum = 0;
        long run = 0;
        int pending = 0;      ///< simulated configurations not finished yet
        long overruns = 0;
        bool in_use = false;
        std::vector<bool> simulated;     ///< per configuration: simulated here (else reused after the block)
        std::vector<RunRecord> records;  ///< per configuration, until encoded
        std::vector<double> slots;       ///< the item's encoded records, configuration by configuration
    };
    struct LaneSlot {
        RunLanding run;
        LandingWorkspace workspace;
        RunSpec twin_spec;   ///< the run a twin landing integrates
        int item = -1;
        int configuration = 0;
        bool twin = false;   ///< the landing is the twin of (item, configuration)
    };

    /// Encodes the finished record of configuration c; writes the item once all are.
    void finish_record(ItemSlot& item, int configuration) {
        const RunRecord& record = item.records[static_cast<std::size_t>(configuration)];
        if (is_overrun(campaign_, record)) ++item.overruns;
        const std::size_t length = work_.context.codec.length();
        work_.context.codec.encode(
            record, std::span(item.slots).subspan(static_cast<std::size_t>(configuration) * length, length));
        if (--item.pending > 0) return;
        for (int c = 0; c < configurations_; ++c)
            if (item.simulated[static_cast<std::size_t>(c)])
                work_.store.write(work_.context.layout.slot(item.stratum, item.run, c),
                                       std::span(item.slots).subspan(static_cast<std::size_t>(c) * length, length));
        work_.overruns += item.overruns;
        const long done = ++work_.items_done;
        if (work_.options.progress)
            work_.options.progress({done, work_.items_total, work_.overruns.load(), work_.elapsed()});
        item.in_use = false;
    }

    /// Samples the block's next item to simulate, not done yet, into a free slot; −1
    /// when none is left (or the campaign is interrupted).
    int take_item() {
        const long block_items = work_.block_items.back();
        for (;;) {
            if (work_.options.interrupt && work_.options.interrupt->load()) return -1;
            const long i = work_.next.fetch_add(1);
            if (i >= block_items) return -1;
            const auto [stratum, run] = work_.item(i);
            std::uint32_t simulated = 0;  // bit c: configuration c is simulated here (at most 4)
            for (int c = 0; c < configurations_; ++c) simulated |= work_.simulated(stratum, run, c) ? 1U << c : 0U;
            if (simulated == 0) continue;  // every configuration reuses another stratum's landing
            if (work_.already_done && work_.already_done(stratum, run, record_, resume_buffer_)) continue;
            std::size_t free = 0;
            while (items_[free].in_use) ++free;  // a free slot exists: width lanes hold at most width − 1 others
            ItemSlot& item = items_[free];
            work_.context.sampler.sample(work_.context.strata[static_cast<std::size_t>(stratum)], run, item.sampled);
            item.stratum = stratum;
            item.run = run;
            item.pending = std::popcount(simulated);
            for (int c = 0; c < configurations_; ++c) item.simulated[static_cast<std::size_t>(c)] = (simulated >> c) & 1U;
            item.overruns = 0;
            item.in_use = true;
            return static_cast<int>(free);
        }
    }

    BlockWork& work_;
    const Campaign& campaign_;
    int configurations_;
    std::vector<ItemSlot> items_;
    std::vector<LaneSlot> lanes_;
    long landings_ = 0;
    int current_ = -1;
    int next_configuration_ = 0;
    RunRecord record_;  ///< scratch for reading back finished items
    std::vector<std::pair<int, int>> twins_waiting_;  ///< (item, configuration) whose twin is to run
    std::vector<double> resume_buffer_;
};

/// Fills the records of block [first, last) that reuse another stratum's landing
/// (CampaignContext::reused_source): the source's landing with this run's own strata,
/// weight and fault draws, its twin set as simulating it would. A source not finished
/// (an interrupted block) leaves its slot for the resume. Returns the items it completed
/// that had nothing to simulate.
long fill_reused_records(const CampaignContext& context, RecordStore& store, long range_first, long first,
                         long last, int threads) {
    const RecordLayout& layout = context.layout;
    const auto configurations = static_cast<int>(context.campaign.configurations.size());
    std::vector<std::pair<int, long>> items;
    for (int s = 0; s < layout.strata(); ++s)
        for (long run = layout.runs_within(s, first); run < layout.runs_within(s, last); ++run)
            for (int c = 0; c < configurations; ++c)
                if (context.reused_source(s, run, c, range_first) >= 0) {
                    items.emplace_back(s, run);
                    break;
                }
    std::atomic<long> completed{0};
    const std::size_t length = context.codec.length();
#pragma omp parallel num_threads(threads)
    {
        SampledRun sampled;
        RunRecord source, record;
        RunSpec unused;
        std::vector<double> slot(length);
#pragma omp for schedule(dynamic, 64)
        for (std::size_t i = 0; i < items.size(); ++i) {
            const auto [stratum, run] = items[i];
            context.sampler.sample(context.strata[static_cast<std::size_t>(stratum)], run, sampled);
            bool all_reused = true;  // and all written: the item is complete without a simulation
            for (int c = 0; c < configurations; ++c) {
                const int from = context.reused_source(stratum, run, c, range_first);
                all_reused = all_reused && from >= 0;
                if (from < 0) continue;
                store.read(layout.slot(from, run, c), slot);
                if (!context.records.read(slot, {store.name(), from, run, c}, source)) {
                    all_reused = false;
                    continue;
                }
                fill_record(sampled, stratum, run, c, RunOutcome{source.landing, source.monitor_trip_time_s}, record);
                twin_needs_simulation(context, sampled, record, unused);
                context.codec.encode(record, slot);
                store.write(layout.slot(stratum, run, c), slot);
            }
            if (all_reused) ++completed;
        }
    }
    return completed;
}

}  // namespace

EngineResult run_campaign(const Campaign& campaign, RecordStore& store, const EngineOptions& options) {
    const CampaignContext context(campaign, options.reuse_inert);
    const RecordLayout& layout = context.layout;
    const auto configurations = static_cast<int>(campaign.configurations.size());
    const std::size_t length = context.codec.length();
    const long begin = options.run_begin;
    const long end = options.run_end < 0 ? campaign.runs : options.run_end;
    // Blocks exist for the stopping rule; without one the whole range is one block, so
    // the lanes drain (and threads wait) only once, at the end.
    const long block = options.block_runs > 0        ? options.block_runs
                       : options.stop_after_block ? std::max(64L, (campaign.runs + 9) / 10)
                                                  : std::max(1L, end - begin);
    long items_total = 0;
    for (int s = 0; s < layout.strata(); ++s) items_total += layout.runs_within(s, end) - layout.runs_within(s, begin);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    // What a previous (interrupted) attempt already finished: only the written parts of
    // the store are read, so a fresh or barely started huge campaign starts at once.
    const auto written = store.written_slot_ranges();
    const std::size_t slots_per_item = static_cast<std::size_t>(configurations);
    RunRecord scratch;
    std::vector<double> item_slots(length * slots_per_item);
    // True when every simulated record of (stratum, run) is in the store.
    const auto finished = [&](int stratum, long run, RunRecord& record, std::span<double> buffer, long* item_overruns) {
        const std::size_t first = layout.slot(stratum, run, 0);
        const bool any_written = std::any_of(written.begin(), written.end(), [&](const auto& range) {
            return first < range.second && first + slots_per_item > range.first;
        });
        if (!any_written) return false;
        store.read_many(first, slots_per_item, buffer);
        bool simulated_any = false;  // an item with none is completed (and counted) by fill_reused_records
        for (int c = 0; c < configurations; ++c) {
            if (context.reused_source(stratum, run, c, begin) >= 0) continue;
            simulated_any = true;
            const auto slot = buffer.subspan(static_cast<std::size_t>(c) * length, length);
            if (!context.records.read(slot, {store.name(), stratum, run, c}, record)) return false;
            if (item_overruns && is_overrun(campaign, record)) ++*item_overruns;
        }
        return simulated_any;
    };
    std::atomic<long> items_done{0}, overruns{0};
    std::size_t next_item = 0;  // ranges ascend; one item may straddle two
    for (const auto& [first_slot, last_slot] : written)
        for (std::size_t item = std::max(next_item, first_slot / slots_per_item);
             item < (last_slot + slots_per_item - 1) / slots_per_item && item < layout.items(); next_item = ++item) {
            const auto [stratum, run] = layout.item_position(item);
            if (run < layout.runs_within(stratum, begin) || run >= layout.runs_within(stratum, end)) continue;
            long item_overruns = 0;
            if (finished(stratum, run, scratch, item_slots, &item_overruns)) {
                ++items_done;
                overruns += item_overruns;
            }
        }

    EngineResult result;
    result.runs_done = begin;
    const int width = options.lane_width > 0 ? options.lane_width : widest_lane_width();
    for (long first = begin; first < end; first += block) {
        const long last = std::min(first + block, end);
        BlockWork work{.context = context,
                       .store = store,
                       .options = options,
                       .first = first,
                       .last = last,
                       .range_first = begin,
                       .items_done = items_done,
                       .overruns = overruns,
                       .items_total = items_total,
                       .elapsed = elapsed};
        for (int s = 0; s < layout.strata(); ++s)
            work.block_items.push_back((s == 0 ? 0 : work.block_items.back()) + layout.runs_within(s, last) -
                                       layout.runs_within(s, first));
        if (!written.empty())
            work.already_done = [&](int stratum, long run, RunRecord& record, std::span<double> buffer) {
                return finished(stratum, run, record, buffer, nullptr);
            };
        run_on_threads(
            options.threads,
            [&] {
                WorkerQueue queue(work, width);
                run_landings(width, context.design, context.settings, queue);
                work.landings += queue.landings();
            },
            [&] { work.next = std::numeric_limits<long>::max() / 2; });  // the other threads take no new item
        result.landings += work.landings;
        items_done += fill_reused_records(context, store, begin, first, last, options.threads);
        if (options.progress) options.progress({items_done.load(), items_total, overruns.load(), elapsed()});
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
    const CampaignContext context(campaign, false);
    SampledRun sampled;
    context.sampler.sample(context.strata[static_cast<std::size_t>(stratum)], run, sampled);
    sampled.spec.configuration = campaign.configurations[static_cast<std::size_t>(configuration)];
    LandingWorkspace workspace;
    const RunOutcome outcome = simulate_run(sampled.spec, context.design, context.settings, workspace, observer);
    RunRecord record;
    fill_record(sampled, stratum, run, configuration, outcome, record);
    RunSpec twin_spec;
    if (twin_needs_simulation(context, sampled, record, twin_spec))
        set_simulated_twin(record, simulate_run(twin_spec, context.design, context.settings, workspace).landing);
    if (record.twin.source != TwinSource::no_fault_stratum) return record;
    const RunRecord twin = replay_run(campaign, 0, run, configuration);
    record.twin = {TwinSource::no_fault_stratum, twin.landing.status, twin.landing.stop_distance_m, 0};
    return record;
}

}  // namespace isbs
