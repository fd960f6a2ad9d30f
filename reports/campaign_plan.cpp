#include "campaign_plan.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "allocation.h"
#include "campaign_rows.h"

namespace isbs {

CampaignPlan plan_campaign(const Campaign& campaign) {
    const std::vector<Stratum> strata = campaign_strata(campaign);
    CampaignPlan plan;
    for (std::size_t s = 0; s < strata.size(); ++s)
        plan.strata.push_back({strata[s].label, strata[s].weight, campaign.stratum_runs[s], {}, {}});
    const long equal_runs = campaign.target ? equal_runs_for_target(campaign, strata) : 0;
    for (const Configuration configuration : campaign.configurations) {
        const std::vector<int> sources = source_strata(campaign, strata, configuration);
        ConfigurationPlan c{configuration};
        long simulated_strata = 0;
        for (std::size_t s = 0; s < strata.size(); ++s) {
            const auto source = static_cast<std::size_t>(sources[s]);
            plan.strata[s].landings_of.push_back(strata[source].label);
            if (source == s) {
                c.landings += campaign.stratum_runs[s];
                ++simulated_strata;
            } else if (source == 0) {
                plan.strata[s].inert_in.push_back(configuration);
            }
        }
        // The bound the statistics will show with no attributable event (campaign_rows.h).
        const CombinationScope acting = acting_combinations(campaign, configuration);
        std::vector<CombinationCount> counts;
        for (std::size_t s = 0; s < strata.size(); ++s)
            if (acting.contains(strata[s].mask)) counts.push_back({strata[s].mask, strata[s].weight, 0, campaign.stratum_runs[s]});
        c.zero_event_upper_per_landing =
            counts.empty() ? 0.0 : combination_estimate(campaign, counts, acting, campaign.confidence).high;
        c.zero_event_upper_per_flight_hour = c.zero_event_upper_per_landing / campaign.flight_hours;
        c.equal_runs_per_stratum = equal_runs;
        c.equal_landings = equal_runs * simulated_strata;
        plan.landings_total += c.landings;
        plan.configurations.push_back(c);
    }
    return plan;
}

std::string plan_line(const Campaign& campaign, const CampaignPlan& plan) {
    std::ostringstream line;
    long inert = 0;
    for (const PlannedStratum& s : plan.strata) inert += s.inert_in.empty() ? 0 : 1;
    line << "plan: " << plan.strata.size() << (plan.strata.size() == 1 ? " stratum" : " strata");
    if (inert > 0) line << " (" << inert << " inert in some configuration)";
    line << ", " << plan.landings_total << " landings (";
    for (std::size_t c = 0; c < plan.configurations.size(); ++c) {
        const ConfigurationPlan& p = plan.configurations[c];
        line << (c == 0 ? "" : ", ") << configuration_info(p.configuration).id << " " << p.landings;
    }
    line << ")";
    if (campaign.in_mode<StratifiedSettings>()) {
        line << "; failure risk upper bound if no attributable event occurs, per flight hour: ";
        for (std::size_t c = 0; c < plan.configurations.size(); ++c) {
            const ConfigurationPlan& p = plan.configurations[c];
            line << (c == 0 ? "" : ", ") << configuration_info(p.configuration).id << " "
                 << std::setprecision(3) << p.zero_event_upper_per_flight_hour;
        }
    }
    return line.str();
}

namespace {

/// N (1 − p0): the states of a level's chains after their seeds.
long further_level_landings(const SubsetSettings& s) {
    return std::lround(static_cast<double>(s.samples_per_level) * (1.0 - s.level_probability));
}

}  // namespace

long subset_max_landings(const Campaign& campaign) {
    const SubsetSettings& s = campaign.settings<SubsetSettings>();
    return s.samples_per_level + static_cast<long>(s.max_levels - 1) * further_level_landings(s);
}

std::string subset_plan_line(const Campaign& campaign) {
    const SubsetSettings& s = campaign.settings<SubsetSettings>();
    std::ostringstream line;
    line << "plan: subset simulation in " << campaign.configurations.size()
         << (campaign.configurations.size() == 1 ? " configuration" : " configurations") << ", adaptive cost: "
         << s.samples_per_level << " landings at level 0, at most "
         << further_level_landings(s)
         << " at each further level (about log P / log " << s.level_probability << " levels, not known in advance), "
         << "at most " << subset_max_landings(campaign) << " per configuration (" << s.max_levels << " levels)";
    return line.str();
}

}  // namespace isbs
