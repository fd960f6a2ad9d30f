#pragma once
// Fault-combination strata (docs/faults.md, "Strata"; docs/statistics.md,
// "Stratified (Bonferroni)").
// Stratified mode enumerates every combination of at most max_order faults; a
// stratum forces its faults present and the others absent, and its weight is the
// exact probability of that combination and no other. Plain Monte Carlo and
// importance sampling use one stratum, "all", of weight 1 with nothing forced.

#include <cstdint>
#include <string>
#include <vector>

#include "campaign.h"

namespace isbs {

struct Stratum {
    std::vector<int> forced;   ///< indices into Campaign::faults, ascending
    double weight;             ///< P(exactly these faults), or 1 for "all"
    std::string label;         ///< "no-fault", "pump-shaft-shear", "a+b", or "all"
    bool sampled_faults;       ///< faults drawn by probability (the "all" stratum)
    std::uint64_t mask;        ///< `forced` as a bit mask (bit i: campaign fault i)
};

/// The campaign's strata in a fixed order: no-fault, singles in file order, pairs…
std::vector<Stratum> campaign_strata(const Campaign& campaign);

/// Probability mass of the combinations not enumerated, P(more than max_order
/// faults) (0 outside stratified mode).
double residual_mass(const Campaign& campaign);

/// The part of residual_mass in combinations that hold at least one fault of
/// `relevant` (bit i: campaign fault i): P(more than max_order faults, ≥ 1 relevant).
double residual_mass(const Campaign& campaign, std::uint64_t relevant);

/// A fault combination as a bit mask (bit i: campaign fault i present).
std::uint64_t combination_mask(const std::vector<int>& faults);

/// P(exactly the faults of `mask` present) = Π_{i∈F} p_i Π_{i∉F} (1 − p_i).
double combination_probability(const Campaign& campaign, std::uint64_t mask);

/// "no-fault", or the fault names joined by "+", in campaign order.
std::string combination_label(const Campaign& campaign, std::uint64_t mask);

/// The campaign's faults that act in `configuration` (fault_acts_in), as a mask.
std::uint64_t acting_faults(const Campaign& campaign, Configuration configuration);

/// For each stratum, the stratum of its faults that act in `configuration`: itself when
/// all do; otherwise its landings there are those of that smaller combination (the
/// inert faults change nothing), and 0, the no-fault stratum, when none acts.
std::vector<int> source_strata(const Campaign& campaign, const std::vector<Stratum>& strata,
                               Configuration configuration);

}  // namespace isbs
