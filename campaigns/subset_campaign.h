#pragma once
// mode = "subset" (docs/statistics.md, "Subset simulation"): P(stop distance > runway, no
// fault) by subset simulation (subset_simulation.h), one run per configuration. Each
// campaign input is one standard normal coordinate z_j, taken to its own distribution
// through u_j = Φ(z_j) = ½ erfc(−z_j / √2) and its quantile function (set_input; the
// runway: its category), so the chains move in the inputs' own probability measure.
// The landing is the fault-free landing of that plant and runway in the configuration;
// its response is the stop distance when it stopped, +∞ otherwise (not stopped, ended
// past the runway and its margin, numerical failure: all count as exceeding). The
// failure threshold is y* = runway_length_m. Batches run on landing_batch.h, and
// SubsetSettings::seed is the campaign seed: the outcome is a pure function of it.

#include <span>
#include <vector>

#include "campaign.h"
#include "landing_batch.h"
#include "subset_simulation.h"

namespace isbs {

struct SubsetOutcome {
    Configuration configuration = Configuration::isbs;
    SubsetRun run{};
    long numerical_failures = 0;  ///< landings whose integration failed (counted as exceeding)
};

/// u = Φ(z), kept strictly inside (0, 1) so that every quantile function is finite.
double normal_to_uniform(double z);

/// The run of the standard normal point `z` (one coordinate per campaign input) in `configuration`.
void subset_run_spec(const Campaign& campaign, std::span<const double> z, Configuration configuration, RunSpec& spec);

/// The response of a landing: its stop distance when it stopped, else +∞.
double subset_response(const LandingResult& landing);

/// The bytes a subset campaign holds at its peak, its worst case (every run to
/// max_levels): each configuration keeps every level's N responses (L N doubles),
/// and one level in flight holds two levels' points and responses (2 N (d + 1)
/// doubles), its order of responses (N indices) and the batch's runs and outcomes.
double subset_campaign_memory_bytes(const Campaign& campaign);

/// InputError naming samples_per_level when subset_campaign_memory_bytes exceeds the
/// memory this process may use (memory_budget.h).
void check_subset_campaign_fits(const Campaign& campaign);

/// One subset simulation per campaign configuration, in the campaign's order;
/// BatchInterrupted when options.interrupt stops it.
std::vector<SubsetOutcome> run_subset_campaign(const Campaign& campaign, const LandingBatchOptions& options);

}  // namespace isbs
