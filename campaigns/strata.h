#pragma once
// Fault-combination strata (STATISTICS.md "Stratified by fault combination").
// Stratified mode enumerates every combination of at most max_order faults; a
// stratum forces its faults present and the others absent, and its weight is the
// exact probability of that combination and no other. Plain Monte Carlo and
// importance sampling use one stratum, "all", of weight 1 with nothing forced.

#include <string>
#include <vector>

#include "campaign.h"

namespace isbs {

struct Stratum {
    std::vector<int> forced;   ///< indices into Campaign::faults, ascending
    double weight;             ///< P(exactly these faults), or 1 for "all"
    std::string label;         ///< "no-fault", "pump-shaft-shear", "a+b", or "all"
    bool sampled_faults;       ///< faults drawn by probability (the "all" stratum)
};

/// The campaign's strata in a fixed order: no-fault, singles in file order, pairs…
std::vector<Stratum> campaign_strata(const Campaign& campaign);

/// Probability mass of the combinations not enumerated, P(more than max_order
/// faults) (0 outside stratified mode).
double residual_mass(const Campaign& campaign);

}  // namespace isbs
