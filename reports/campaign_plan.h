#pragma once
// What a campaign will cost and prove, worked out from its file alone (no landing):
// each stratum's weight and runs, where its landings come from in each configuration
// (simulated, or those of the stratum without its inert faults), the landings each
// configuration simulates, and the failure risk's upper bound if no attributable
// event occurs — computed by the same estimator the campaign's statistics use.

#include <string>
#include <vector>

#include "campaign.h"
#include "strata.h"

namespace isbs {

struct PlannedStratum {
    std::string label;
    double weight = 0;
    long runs = 0;
    std::vector<Configuration> inert_in;   ///< no fault of it acts there: a structural zero
    /// Per campaign configuration: the stratum whose landings it has there (itself: simulated).
    std::vector<std::string> landings_of;
};

struct ConfigurationPlan {
    Configuration configuration;
    long landings = 0;                     ///< simulated
    double zero_event_upper_per_landing = 0;
    double zero_event_upper_per_flight_hour = 0;
    /// The same campaign with allocation = "equal" and the bound of the target: runs per
    /// stratum and landings (0 when the campaign has no target).
    long equal_runs_per_stratum = 0;
    long equal_landings = 0;
};

struct CampaignPlan {
    std::vector<PlannedStratum> strata;
    std::vector<ConfigurationPlan> configurations;
    long landings_total = 0;
};

CampaignPlan plan_campaign(const Campaign& campaign);

/// One line: strata, landings per configuration and in all, the zero-event bound.
std::string plan_line(const Campaign& campaign, const CampaignPlan& plan);

/// Subset mode's cost, adaptive: N landings at level 0, at most N (1 − p0) at each further
/// level (the chains' seeds are not landed again), up to max_levels levels per configuration;
/// how many levels is not known in advance (about log P / log p0).
long subset_max_landings(const Campaign& campaign);
/// One line for a subset campaign: the per-level cost and the most it can spend.
std::string subset_plan_line(const Campaign& campaign);

}  // namespace isbs
