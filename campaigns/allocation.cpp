#include "allocation.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "input_error.h"
#include "text.h"

namespace isbs {
namespace {

/// One target configuration's strata in scope (an acting fault: where an attributable
/// event can happen), with the constants of their zero-event bound.
struct TargetProblem {
    std::vector<std::size_t> strata;   ///< indices into the campaign's strata
    std::vector<double> weights;
    double log_alpha_share;            ///< L = ln(α / 2m) < 0: U(n) = 1 − e^{L/n}
    double budget;                     ///< T − r, what the strata in scope may add up to
};

/// The runs minimising slope · n + w U(n): on n ≥ |L|/2, where U is convex (w |U'(n)| =
/// w |L| e^{L/n} / n² decreases), where w |U'(n)| = slope (bisection on log n); or one
/// run, when that costs less (a stratum too light to be worth more).
double runs_at_slope(double weight, double log_alpha_share, double slope) {
    const double magnitude = -log_alpha_share;
    const auto steepness = [&](double n) { return weight * magnitude * std::exp(log_alpha_share / n) / (n * n); };
    const auto cost = [&](double n) { return slope * n - weight * std::expm1(log_alpha_share / n); };
    double low = std::max(1.0, magnitude / 2), high = 1e15;
    if (steepness(low) > slope) {
        for (int i = 0; i < 200 && high / low > 1 + 1e-12; ++i) {
            const double mid = std::sqrt(low * high);
            (steepness(mid) > slope ? low : high) = mid;
        }
        low = high;
    }
    return cost(1.0) <= cost(low) ? 1.0 : low;
}

/// Each stratum's runs at a common slope, rounded up (`round_up`) or down, within [min_runs, max_runs].
std::vector<long> runs_for_slope(const TargetProblem& problem, const Campaign& campaign, double slope,
                                 bool round_up = true) {
    std::vector<long> runs;
    for (const double w : problem.weights) {
        const double exact = runs_at_slope(w, problem.log_alpha_share, slope);
        const double n = round_up ? std::ceil(exact) : std::floor(exact);
        runs.push_back(static_cast<long>(std::clamp(n, static_cast<double>(campaign.min_runs),
                                                    static_cast<double>(campaign.max_runs))));
    }
    return runs;
}

double zero_event_bound(const TargetProblem& problem, const std::vector<long>& runs) {
    double bound = 0;
    for (std::size_t j = 0; j < runs.size(); ++j)
        bound += problem.weights[j] * -std::expm1(problem.log_alpha_share / static_cast<double>(runs[j]));
    return bound;
}

/// The fewest runs per stratum in scope reaching the budget (all at max_runs when
/// nothing does): the common slope found by bisection on its logarithm, then, from
/// those runs rounded down, one run at a time where it lowers the bound most (the
/// greedy step is exact for a separable convex bound) until the budget is met.
std::vector<long> solve(const TargetProblem& problem, const Campaign& campaign) {
    double steep = 1e300, flat = 1e-300;   // steep: few runs (infeasible); flat: many runs
    if (zero_event_bound(problem, runs_for_slope(problem, campaign, flat)) > problem.budget)
        return runs_for_slope(problem, campaign, flat);
    for (int i = 0; i < 300 && steep / flat > 1 + 1e-13; ++i) {
        const double mid = std::sqrt(steep * flat);
        (zero_event_bound(problem, runs_for_slope(problem, campaign, mid)) <= problem.budget ? flat : steep) = mid;
    }
    std::vector<long> runs = runs_for_slope(problem, campaign, flat, false);
    const auto term = [&](std::size_t j, long n) {
        return problem.weights[j] * -std::expm1(problem.log_alpha_share / static_cast<double>(n));
    };
    while (zero_event_bound(problem, runs) > problem.budget) {
        std::size_t best = runs.size();
        double best_gain = -1;
        for (std::size_t j = 0; j < runs.size(); ++j) {
            if (runs[j] >= campaign.max_runs) continue;
            const double gain = term(j, runs[j]) - term(j, runs[j] + 1);
            if (gain > best_gain) {
                best_gain = gain;
                best = j;
            }
        }
        ++runs[best];  // a stratum below max_runs exists: all at the rounded-up runs meet the budget
    }
    return runs;
}

}  // namespace

long equal_runs_for_target(const Campaign& campaign, const std::vector<Stratum>& strata) {
    const double alpha = 1 - campaign.confidence;
    long runs = 1;
    for (const Configuration configuration : campaign.target->configurations) {
        const std::uint64_t acting = acting_faults(campaign, configuration);
        double weight = 0;
        long counted = 0;
        for (const Stratum& s : strata)
            if ((s.mask & acting) != 0 && s.weight > 0) {
                weight += s.weight;
                ++counted;
            }
        if (counted == 0) continue;
        // U(n) = 1 − e^{L/n} ≤ u  ⇔  n ≥ L / ln(1 − u).
        const double share = (target_per_landing(campaign) - residual_mass(campaign, acting)) / weight;
        const double log_alpha_share = std::log(alpha / (2.0 * static_cast<double>(counted)));
        long n = share >= 1 ? 1 : static_cast<long>(std::ceil(log_alpha_share / std::log1p(-share)));
        while (n > 1 && weight * zero_event_upper(n - 1, alpha / static_cast<double>(counted)) <= share * weight) --n;
        runs = std::max(runs, n);
    }
    return runs;
}

void apply_allocation(Campaign& campaign) {
    campaign.stratum_runs = allocate_runs(campaign, campaign_strata(campaign));
    campaign.runs = *std::max_element(campaign.stratum_runs.begin(), campaign.stratum_runs.end());
}

double zero_event_upper(long trials, double alpha) {
    return -std::expm1(std::log(alpha / 2) / static_cast<double>(trials));
}

double target_per_landing(const Campaign& campaign) {
    const AllocationTarget& target = *campaign.target;
    return target.per == CriterionPer::flight_hour ? target.upper * campaign.flight_hours : target.upper;
}

std::vector<long> allocate_runs(const Campaign& campaign, const std::vector<Stratum>& strata) {
    if (campaign.allocation == RunAllocation::equal) return std::vector<long>(strata.size(), campaign.runs);

    const double alpha = 1 - campaign.confidence;
    const double target = target_per_landing(campaign);
    std::vector<long> runs(strata.size(), campaign.min_runs);
    for (const Configuration configuration : campaign.target->configurations) {
        const std::uint64_t acting = acting_faults(campaign, configuration);
        TargetProblem problem;
        for (std::size_t s = 0; s < strata.size(); ++s)
            if ((strata[s].mask & acting) != 0 && strata[s].weight > 0) {
                problem.strata.push_back(s);
                problem.weights.push_back(strata[s].weight);
            }
        const double residual = residual_mass(campaign, acting);
        problem.budget = target - residual;
        if (problem.budget <= 0)
            throw InputError({campaign.file, 0, "campaign.target_upper"},
                             "unreachable in " + std::string(configuration_info(configuration).id) +
                                 ": the fault combinations beyond max_order = " + std::to_string(campaign.settings<StratifiedSettings>().max_order) +
                                 " alone weigh " + significant_text(residual, 6) + " per landing, the target is " +
                                 significant_text(target, 6) + " per landing; raise max_order");
        if (problem.strata.empty()) continue;  // no fault acts there: the failure risk is exactly 0
        problem.log_alpha_share = std::log(alpha / (2.0 * static_cast<double>(problem.strata.size())));
        const std::vector<long> needed = solve(problem, campaign);
        for (std::size_t j = 0; j < needed.size(); ++j)
            runs[problem.strata[j]] = std::max(runs[problem.strata[j]], needed[j]);
    }

    // Every stratum at least as many runs as each stratum it is a part of (the larger
    // combinations come later in campaign_strata order), the no-fault stratum the most.
    std::unordered_map<std::uint64_t, std::size_t> index;
    for (std::size_t s = 0; s < strata.size(); ++s) index.emplace(strata[s].mask, s);
    for (std::size_t s = strata.size(); s-- > 1;)
        for (const int fault : strata[s].forced) {
            const std::size_t part = index.at(strata[s].mask & ~(std::uint64_t{1} << fault));
            runs[part] = std::max(runs[part], runs[s]);
        }
    return runs;
}

}  // namespace isbs
