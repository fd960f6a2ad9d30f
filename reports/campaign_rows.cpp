#include "campaign_rows.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "intervals.h"
#include "record_layout.h"
#include "record_reader.h"

namespace isbs {
namespace {

/// P(the combination drawn is in scope) = [no_fault] Π_i (1 − p_i) + 1 − Π_{i∈faults} (1 − p_i).
double scope_mass(const Campaign& campaign, const CombinationScope& scope) {
    double none = 1.0, none_relevant = 1.0;
    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        const double absent = 1.0 - campaign.faults[i].probability;
        none *= absent;
        if ((scope.faults >> i) & 1U) none_relevant *= absent;
    }
    return (scope.no_fault ? none : 0.0) + (1.0 - none_relevant);
}

}  // namespace

std::vector<Rows> read_rows(const Campaign& campaign, const RecordStore& store, long units_begin, long units_end,
                            const std::function<void(const RunRecord&)>& each_record) {
    std::vector<Rows> rows(campaign.configurations.size());
    for_each_record(campaign, store, units_begin, units_end, [&](const RunRecord& r) {
        if (each_record) each_record(r);
        std::uint64_t mask = 0;
        for (std::size_t i = 0; i < r.faults.size(); ++i)
            if (r.faults[i].present) mask |= std::uint64_t{1} << i;
        const bool twin_known = r.twin.source != TwinSource::not_needed;
        rows[static_cast<std::size_t>(r.configuration)].push_back(
            {r.stratum, r.run, r.weight, r.landing.stop_distance_m,
             r.landing.brake_pressure_median_pa.value_or(std::nan("")), is_overrun(campaign, r),
             r.landing.status != LandingStatus::ok, attribution(campaign, r), r.twin.source,
             twin_known ? r.twin.stop_distance_m : std::nan(""), r.twin.integrator_steps,
             r.landing.integrator.accepted_steps, mask, r.landing.status});
    });
    return rows;
}

std::vector<Rows> read_rows(const Campaign& campaign, const RecordStore& store, long runs_done,
                            const std::function<void(const RunRecord&)>& each_record) {
    return read_rows(campaign, store, 0, runs_done, each_record);
}

std::vector<double> row_weights(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                long runs_done) {
    std::vector<double> weights;
    weights.reserve(rows.size());
    const RecordLayout layout(campaign);
    for (const Row& row : rows) {
        const auto n = static_cast<double>(layout.runs_within(row.stratum, runs_done));
        if (campaign.in_mode<StratifiedSettings>())
            weights.push_back(strata[static_cast<std::size_t>(row.stratum)].weight / n);
        else
            weights.push_back(row.weight / n);
    }
    return weights;
}

CombinationScope every_combination() { return {}; }
CombinationScope no_fault_combination() { return {true, 0}; }
CombinationScope faulty_combinations() { return {false, ~std::uint64_t{0}}; }

CombinationScope acting_combinations(const Campaign& campaign, Configuration configuration) {
    return {false, acting_faults(campaign, configuration)};
}

EventTally::EventTally(const Campaign& campaign, const std::vector<Stratum>& strata, RowPredicate event,
                       CombinationScope scope)
    : campaign_(campaign), event_(std::move(event)), scope_(scope) {
    if (campaign.replicated_design()) {
        replicate_events_.assign(static_cast<std::size_t>(campaign.replicates()), 0);
        replicate_trials_.assign(static_cast<std::size_t>(campaign.replicates()), 0);
    }
    if (!campaign.in_mode<StratifiedSettings>()) return;
    stratum_index_.assign(strata.size(), -1);
    for (std::size_t s = 0; s < strata.size(); ++s) {
        if (!scope.contains(strata[s].mask)) continue;
        stratum_index_[s] = static_cast<long>(counts_.size());
        counts_.push_back({strata[s].mask, strata[s].weight, 0, 0});
    }
}

void EventTally::add(const Row& row) {
    ++trials_;
    const bool event = scope_.contains(row.fault_mask) && event_(row);
    if (!replicate_trials_.empty()) {
        const auto r = static_cast<std::size_t>(campaign_.replicate_of(row.run));
        ++replicate_trials_[r];
        replicate_events_[r] += event ? 1 : 0;
    }
    if (!scope_.contains(row.fault_mask)) return;
    events_ += event ? 1 : 0;
    CombinationCount* count = nullptr;
    if (campaign_.in_mode<StratifiedSettings>()) {
        const long k = stratum_index_[static_cast<std::size_t>(row.stratum)];
        if (k < 0) return;
        count = &counts_[static_cast<std::size_t>(k)];
    } else {
        auto [it, fresh] = by_mask_.try_emplace(row.fault_mask, CombinationCount{row.fault_mask, 0.0, 0, 0});
        if (fresh) it->second.weight = combination_probability(campaign_, row.fault_mask);
        count = &it->second;
    }
    ++count->trials;
    count->events += event ? 1 : 0;
}

std::vector<CombinationCount> EventTally::counts() const {
    if (campaign_.in_mode<StratifiedSettings>()) return counts_;
    std::vector<CombinationCount> counts;
    for (const auto& [mask, count] : by_mask_) counts.push_back(count);
    return counts;
}

ProbabilityEstimate EventTally::estimate(double confidence) const {
    ProbabilityEstimate e;
    e.confidence = confidence;
    e.events = events_;
    e.trials = trials_;
    if (scope_mass(campaign_, scope_) == 0.0) {
        // No combination the event can occur in: exactly 0, whatever the mode.
        e.ci_low = e.ci_high = 0.0;
        e.method = "structural zero: no fault combination it can occur in (no campaign fault acts here)";
        return e;
    }
    if (campaign_.replicated_design()) return replicate_estimate(e);
    if (campaign_.plain_sampling()) {
        const Interval ci = clopper_pearson(e.events, e.trials, confidence);
        e.probability = e.trials > 0 ? static_cast<double>(e.events) / static_cast<double>(e.trials) : 0.0;
        e.ci_low = ci.low;
        e.ci_high = ci.high;
        e.method = "Clopper-Pearson";
        return e;
    }
    // Stratified, or importance sampling grouped by fault combination: Σ w_s k_s / n_s
    // with Bonferroni-combined Clopper–Pearson bounds (docs/statistics.md, "Stratified (Bonferroni)").
    const StratifiedEstimate estimate = combination_estimate(campaign_, counts(), scope_, confidence);
    e.probability = estimate.estimate;
    e.ci_low = estimate.low;
    e.ci_high = estimate.high;
    e.method = campaign_.in_mode<StratifiedSettings>()
                   ? "stratified, Bonferroni-combined Clopper-Pearson"
                   : "importance sampling grouped by fault combination, Bonferroni-combined Clopper-Pearson";
    return e;
}

ProbabilityEstimate EventTally::replicate_estimate(ProbabilityEstimate e) const {
    // Each complete replicate's frequency is an unbiased estimate (every point of a
    // randomised design is uniform); the R are independent: a t-interval.
    std::vector<double> frequencies;
    const long points = campaign_.runs / campaign_.replicates();
    for (std::size_t r = 0; r < replicate_trials_.size(); ++r)
        if (replicate_trials_[r] == points)
            frequencies.push_back(static_cast<double>(replicate_events_[r]) / static_cast<double>(points));
    const MeanInterval t = mean_interval(frequencies, e.confidence);
    const std::string design(design_name(campaign_.settings<MonteCarloSettings>().design));
    e.probability = frequencies.empty() ? 0.0 : t.mean;
    if (frequencies.size() >= 2 && t.high > t.low) {
        e.ci_low = std::max(0.0, t.low);
        e.ci_high = std::min(1.0, t.high);
        e.method = "Student-t over " + std::to_string(frequencies.size()) + " independent " + design + " replicates";
        return e;
    }
    // Every complete replicate saw the same frequency (0 when the event is rare): the
    // t-interval has no spread to go on. Clopper–Pearson over the pooled runs stands in:
    // exact for independent runs; a Latin hypercube's variance is at most n/(n − 1)
    // times theirs (Owen 1997), a scrambled net's at most a constant that can exceed 1,
    // so under these designs it is approximate, and the method says which it is.
    const long trials = points * static_cast<long>(frequencies.size());
    long events = 0;
    for (std::size_t r = 0; r < replicate_trials_.size(); ++r)
        if (replicate_trials_[r] == points) events += replicate_events_[r];
    const Interval ci = clopper_pearson(events, trials, e.confidence);
    e.ci_low = ci.low;
    e.ci_high = ci.high;
    e.method = "Clopper-Pearson over the pooled runs of " + std::to_string(frequencies.size()) + " " + design +
               " replicates (the replicates do not differ: no spread for a t-interval)";
    return e;
}

std::vector<CombinationCount> combination_counts(const Campaign& campaign, const std::vector<Stratum>& strata,
                                                 const Rows& rows, const RowPredicate& event,
                                                 const CombinationScope& scope) {
    EventTally tally(campaign, strata, event, scope);
    tally.add(rows);
    return tally.counts();
}

double unsampled_mass(const Campaign& campaign, const std::vector<CombinationCount>& counts,
                      const CombinationScope& scope) {
    if (campaign.in_mode<StratifiedSettings>()) return residual_mass(campaign, scope.faults);
    double covered = 0.0;
    for (const CombinationCount& count : counts) covered += count.weight;
    return std::clamp(scope_mass(campaign, scope) - covered, 0.0, 1.0);
}

StratifiedEstimate combination_estimate(const Campaign& campaign, const std::vector<CombinationCount>& counts,
                                        const CombinationScope& scope, double confidence) {
    std::vector<StratumCount> strata;
    for (const CombinationCount& count : counts) strata.push_back({count.weight, count.events, count.trials});
    return stratified_estimate(strata, unsampled_mass(campaign, counts, scope), confidence);
}

ProbabilityEstimate event_probability(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                      double confidence, const RowPredicate& event, const CombinationScope& scope) {
    EventTally tally(campaign, strata, event, scope);
    tally.add(rows);
    ProbabilityEstimate e = tally.estimate(confidence);
    if (!campaign.in_mode<ImportanceSettings>() || scope_mass(campaign, scope) == 0.0) return e;
    std::vector<double> ratios;
    std::vector<std::uint8_t> flags;
    for (const Row& row : rows) {
        ratios.push_back(row.weight);
        flags.push_back(scope.contains(row.fault_mask) && event(row) ? 1 : 0);
    }
    const WeightedEstimate weighted = weighted_estimate(ratios, flags);
    e.weighted_estimate = weighted.estimate;
    e.effective_sample_size = weighted.effective_sample_size;
    return e;
}

}  // namespace isbs
