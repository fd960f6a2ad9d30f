#include "cut_sets.h"

#include <algorithm>
#include <cmath>

namespace isbs {

FailureCutSets failure_cut_sets(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                Configuration configuration) {
    const CombinationScope scope = acting_combinations(campaign, configuration);
    const auto attributable = [](const Row& row) { return row.attribution == Attribution::overrun; };
    const std::vector<CombinationCount> counts = combination_counts(campaign, strata, rows, attributable, scope);
    const StratifiedEstimate bound = combination_estimate(campaign, counts, scope, campaign.confidence);

    FailureCutSets result;
    result.unsampled_mass = bound.residual_mass;
    result.upper = bound.high;
    result.method = campaign.plain_sampling()
                        ? "runs grouped by fault combination (post-stratified), Bonferroni-combined Clopper-Pearson"
                        : "by fault combination, Bonferroni-combined Clopper-Pearson";
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const CombinationCount& c = counts[i];
        if (c.trials == 0 || c.weight == 0.0) continue;
        const double rate = static_cast<double>(c.events) / static_cast<double>(c.trials);
        const Interval ci = clopper_pearson(c.events, c.trials, campaign.confidence);
        CutSet cut{.mask = c.mask,
                   .label = combination_label(campaign, c.mask),
                   .weight = c.weight,
                   .events = c.events,
                   .trials = c.trials,
                   .conditional = {rate, ci.low, ci.high, campaign.confidence, c.events, c.trials, "Clopper-Pearson", {}, {}},
                   .contribution = c.weight * rate,
                   .upper_conditional = bound.stratum_bounds[i].high,
                   .upper_contribution = c.weight * bound.stratum_bounds[i].high,
                   .cumulative_share = 0.0,
                   .minimal = true};
        result.combinations.push_back(std::move(cut));
    }
    std::stable_sort(result.combinations.begin(), result.combinations.end(), [](const CutSet& a, const CutSet& b) {
        if ((a.events > 0) != (b.events > 0)) return a.events > 0;
        if (a.contribution != b.contribution) return a.contribution > b.contribution;
        return a.upper_contribution > b.upper_contribution;
    });
    for (const CutSet& c : result.combinations) {
        result.estimate += c.contribution;
        result.cut_set_count += c.events > 0 ? 1 : 0;
    }
    // The shares from the contributions scaled by 2^-e, 2^e the largest cut set's weight:
    // exact scaling, so the same bits as Σ contribution / estimate, and still a share
    // where a contribution w k/n falls below the smallest double (it would be 0/0).
    double largest_weight = 0.0;
    for (const CutSet& c : result.combinations)
        if (c.events > 0) largest_weight = std::max(largest_weight, c.weight);
    int exponent = 0;
    std::frexp(largest_weight, &exponent);
    const auto scaled_contribution = [&](const CutSet& c) { return std::ldexp(c.weight, -exponent) * c.conditional.probability; };
    double scaled_estimate = 0.0;
    for (const CutSet& c : result.combinations)
        if (c.events > 0) scaled_estimate += scaled_contribution(c);
    double cumulative = 0.0;
    for (CutSet& c : result.combinations) {
        if (c.events == 0) break;
        cumulative += scaled_contribution(c);
        c.cumulative_share = cumulative / scaled_estimate;
        for (const CutSet& other : result.combinations) {
            if (other.events == 0) break;
            const bool proper_subset = other.mask != c.mask && (other.mask & c.mask) == other.mask;
            if (proper_subset) c.minimal = false;
        }
    }
    return result;
}

}  // namespace isbs
