#pragma once
// The physics-derived cut sets of the failure condition (docs/statistics.md, "Cut sets and fault trees"):
// for one configuration, the fault combinations whose runs had attributable
// overruns, ranked by their contribution w_s k_s / n_s to the failure risk, each with
// P(attributable overrun | combination) and its exact interval. Every combination in
// scope also carries its term of the failure risk's Bonferroni upper bound, so that
// both the estimate and the bound can be exported as fault trees.

#include <cstdint>
#include <string>
#include <vector>

#include "campaign_rows.h"

namespace isbs {

struct CutSet {
    std::uint64_t mask;
    std::string label;                 ///< "pump-shaft-shear", "a+b"
    double weight;                     ///< P(exactly these faults, no other)
    long events;                       ///< attributable overruns in its runs
    long trials;                       ///< its runs
    ProbabilityEstimate conditional;   ///< P(attributable overrun | combination), Clopper–Pearson
    double contribution;               ///< w k / n, its share of the failure-risk estimate
    double upper_conditional;          ///< its Clopper–Pearson upper bound at the Bonferroni level α/m
    double upper_contribution;         ///< w × upper_conditional, its term of the failure-risk upper bound
    double cumulative_share;           ///< Σ contribution of this and the higher-ranked cut sets / estimate
    bool minimal;                      ///< no proper sub-combination had attributable overruns
};

struct FailureCutSets {
    /// Every combination in scope with runs: first the cut sets (events > 0) by
    /// contribution, then the others by upper_contribution.
    std::vector<CutSet> combinations;
    long cut_set_count = 0;            ///< the leading combinations with events
    double estimate = 0;               ///< Σ contribution
    double upper = 0;                  ///< Σ upper_contribution + unsampled_mass (≤ 1)
    double unsampled_mass = 0;         ///< combinations in scope without runs or never enumerated
    std::string method;
};

/// The cut sets of P(attributable overrun) in `configuration`. In monte-carlo mode
/// the runs are grouped by combination after the fact (post-stratified), so the
/// estimate can differ from the plain k/n by the sampling noise of the combinations'
/// frequencies.
FailureCutSets failure_cut_sets(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                Configuration configuration);

}  // namespace isbs
