#pragma once
// The mean stop-distance difference a − b between two configurations over the very
// same sampled landings (common random numbers: row i of both is one landing), as an
// estimate of the mean over the landings the campaign stands for, with its interval at
// the campaign's confidence. Each mode weighs its rows as its other estimators do
// (docs/statistics.md, "Paired comparisons"); d_i = a_i − b_i:
//   plain sampling:  d̄ and the Student-t interval d̄ ± t_{n−1} s/√n;
//   lhs or sobol:    the same over the R replicates' means (a replicate's runs are not
//                    independent);
//   stratified:      Σ_s W_s d̄_s / Σ_s W_s over the sampled strata (W_s = P(exactly the
//                    stratum's faults)), SE² = Σ_s (W_s / Σ W)² s_s² / n_s, and a Student-t
//                    interval with Welch–Satterthwaite degrees of freedom;
//   importance:      the self-normalised Σ L_i d_i / Σ L_i (L_i the likelihood ratios),
//                    SE² = Σ L_i² (d_i − μ)² / (Σ L_i)² (delta method), a normal interval.
// Where the spread cannot be estimated (fewer than two pairs; a stratum of positive
// weight with one run) the bounds are NaN, and the mean too where the sampled strata
// weigh nothing: null in summary.json, "–" in the report.

#include "campaign.h"
#include "campaign_rows.h"
#include "campaign_statistics.h"
#include "intervals.h"
#include "strata.h"

namespace isbs {

MeanInterval paired_stop_distance_difference(const Campaign& campaign, const std::vector<Stratum>& strata,
                                             std::span<const Row> a, std::span<const Row> b);

/// Stratified mode: each sampled stratum's own mean difference (given exactly its
/// faults: what one configuration buys over the other when they occur) with its
/// Student-t interval, NaN bounds below two runs; empty in the other modes.
std::vector<StratumDifference> stratum_stop_distance_differences(const Campaign& campaign,
                                                                 const std::vector<Stratum>& strata,
                                                                 std::span<const Row> a, std::span<const Row> b);

}  // namespace isbs
