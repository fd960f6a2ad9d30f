#pragma once
// How many runs each stratum gets (docs/statistics.md, "Run allocation for a target").
//
// allocation = "equal": `runs` in every stratum. allocation = "target": the fewest runs
// in total such that, if no attributable event occurs, the failure risk's Bonferroni
// upper bound Σ_s w_s U_s + r is at most the target in every target configuration,
// chosen from the weights alone before any run (so the intervals stay exact). With
// k_s = 0 the Clopper–Pearson bound at α/m is U(n) = 1 − (α/2m)^{1/n}, convex and
// decreasing in n, so the optimum of min Σ n_s s.t. Σ w_s U(n_s) ≤ T − r is where
// w_s |U'(n_s)| is the same for every stratum not held at min_runs or max_runs
// (n_s ≈ √w_s for large n). Then the no-fault stratum gets the most runs (it holds
// every run's twin) and every stratum at least as many as any stratum it is a part of
// (a stratum with an inert fault reuses the one without it).

#include <vector>

#include "campaign.h"
#include "strata.h"

namespace isbs {

/// n_s for each stratum (campaign_strata order). InputError (key campaign.target_upper)
/// when the combinations beyond max_order alone weigh more than the target.
std::vector<long> allocate_runs(const Campaign& campaign, const std::vector<Stratum>& strata);

/// The runs per stratum an equal allocation needs to reach the campaign's target in
/// every target configuration: the smallest n with Σ_s w_s U(n) + r ≤ T there.
long equal_runs_for_target(const Campaign& campaign, const std::vector<Stratum>& strata);

/// Sets campaign.stratum_runs from its allocation, and campaign.runs to the largest
/// (done when a campaign file is loaded; again after editing a loaded campaign).
void apply_allocation(Campaign& campaign);

/// The upper Clopper–Pearson bound with no event in n trials at miss probability
/// `alpha` (two-sided): 1 − (α/2)^{1/n}.
double zero_event_upper(long trials, double alpha);

/// The target as a probability per landing (a per-flight-hour target × flight_hours).
double target_per_landing(const Campaign& campaign);

}  // namespace isbs
