#include "campaign_rows.h"

#include <cmath>
#include <map>

#include "engine.h"
#include "intervals.h"
#include "record_reader.h"

namespace isbs {

std::vector<Rows> read_rows(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done) {
    std::vector<Rows> rows(campaign.configurations.size());
    for_each_record(campaign, checkpoint, runs_done, [&](const RunRecord& r) {
        std::uint64_t mask = 0;
        for (std::size_t i = 0; i < r.faults.size(); ++i)
            if (r.faults[i].present) mask |= std::uint64_t{1} << i;
        rows[static_cast<std::size_t>(r.configuration)].push_back(
            {r.stratum, r.run, r.weight, r.landing.stop_distance_m,
             r.landing.brake_pressure_median_pa.value_or(std::nan("")), is_overrun(campaign, r), mask, r.landing.status});
    });
    return rows;
}

std::vector<double> row_weights(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                long runs_done) {
    std::vector<double> weights;
    weights.reserve(rows.size());
    for (const Row& row : rows) {
        const double n = static_cast<double>(runs_done);
        if (campaign.mode == CampaignMode::stratified)
            weights.push_back(strata[static_cast<std::size_t>(row.stratum)].weight / n);
        else
            weights.push_back(row.weight / n);
    }
    return weights;
}

ProbabilityEstimate event_probability(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                      double confidence, double residual, const RowPredicate& event,
                                      const RowPredicate& select, bool add_residual) {
    ProbabilityEstimate e;
    e.confidence = confidence;
    long events = 0;
    for (const Row& row : rows) events += event(row) && select(row) ? 1 : 0;
    e.events = events;
    e.trials = static_cast<long>(rows.size());

    if (campaign.mode == CampaignMode::monte_carlo) {
        const Interval ci = clopper_pearson(events, e.trials, confidence);
        e.probability = e.trials > 0 ? static_cast<double>(events) / static_cast<double>(e.trials) : 0.0;
        e.ci_low = ci.low;
        e.ci_high = ci.high;
        e.method = "Clopper-Pearson";
        return e;
    }

    // Stratified, or importance sampling grouped by fault combination: Σ w_s k_s / n_s
    // with Bonferroni-combined Clopper–Pearson bounds (STATISTICS.md).
    std::vector<StratumCount> counts;
    double covered = 0.0;
    if (campaign.mode == CampaignMode::stratified) {
        for (std::size_t s = 0; s < strata.size(); ++s) {
            StratumCount count{strata[s].weight, 0, 0};
            bool counts_here = false;
            for (const Row& row : rows) {
                if (row.stratum != static_cast<int>(s)) continue;
                ++count.trials;
                counts_here = counts_here || select(row);
                count.events += event(row) && select(row) ? 1 : 0;
            }
            if (counts_here || count.trials == 0) counts.push_back(count);
        }
        e.method = "stratified, Bonferroni-combined Clopper-Pearson";
    } else {
        std::map<std::uint64_t, StratumCount> groups;
        for (const Row& row : rows) {
            if (!select(row)) continue;
            auto [it, fresh] = groups.try_emplace(row.fault_mask, StratumCount{1.0, 0, 0});
            if (fresh)
                for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
                    const double p = campaign.faults[i].probability;
                    it->second.weight *= (row.fault_mask >> i) & 1U ? p : 1.0 - p;
                }
            ++it->second.trials;
            it->second.events += event(row) ? 1 : 0;
        }
        for (const auto& [mask, count] : groups) {
            counts.push_back(count);
            covered += count.weight;
        }
        std::vector<double> ratios;
        std::vector<std::uint8_t> flags;
        for (const Row& row : rows) {
            ratios.push_back(row.weight);
            flags.push_back(event(row) && select(row) ? 1 : 0);
        }
        const WeightedEstimate weighted = weighted_estimate(ratios, flags);
        e.weighted_estimate = weighted.estimate;
        e.effective_sample_size = weighted.effective_sample_size;
        e.method = "importance sampling grouped by fault combination, Bonferroni-combined Clopper-Pearson";
    }
    double unseen = campaign.mode == CampaignMode::stratified ? residual : std::max(0.0, 1.0 - covered);
    if (!add_residual) unseen = 0.0;
    const StratifiedEstimate estimate = stratified_estimate(counts, unseen, confidence);
    e.probability = estimate.estimate;
    e.ci_low = estimate.low;
    e.ci_high = estimate.high;
    return e;
}

}  // namespace isbs
