#pragma once
// The statistics of a subset campaign (mode = "subset", campaigns/subset_campaign.h):
// per configuration P̂(overrun, no fault) with its coefficient of variation δ
// (subset_estimate.h), and the criteria. A criterion on subset_overrun_probability
// compares the estimate with a margin of two estimated CoVs, not a confidence bound:
//     max holds when P̂ (1 + 2δ) ≤ max,    min holds when P̂ (1 − 2δ) ≥ min,
// and fails when the run did not reach the runway within max_levels (its P̂ is then an
// estimate of P(stop distance ≥ the last level's threshold), not of the overrun).

#include <vector>

#include "campaign.h"
#include "campaign_statistics.h"
#include "subset_campaign.h"

namespace isbs {

/// The CoVs a subset criterion's margin is wide.
inline constexpr double kSubsetCovMargin = 2.0;

/// The statistics of the outcomes of run_subset_campaign.
CampaignStatistics subset_campaign_statistics(const Campaign& campaign, const std::vector<SubsetOutcome>& outcomes);

/// The landings plain Monte Carlo needs for the CoV δ of an estimate P:
/// n = (1 − P) / (P δ²) (the CoV of k/n is √((1 − P) / (n P))).
double plain_sampling_landings(double probability, double cov);

}  // namespace isbs
