#include "plan_json.h"

#include <string>

#include "allocation.h"
#include "configurations.h"

namespace isbs {
namespace {

std::string id(Configuration c) { return std::string(configuration_info(c).id); }

}  // namespace

nlohmann::ordered_json plan_json(const Campaign& campaign, const CampaignPlan& plan, const WallTimeEstimate& time) {
    nlohmann::ordered_json j;
    j["campaign"] = campaign.name;
    j["file"] = campaign.file;
    j["mode"] = mode_name(campaign.mode());
    j["allocation"] = campaign.allocation == RunAllocation::target ? "target" : "equal";
    if (campaign.target) {
        nlohmann::ordered_json configurations = nlohmann::ordered_json::array();
        for (const Configuration c : campaign.target->configurations) configurations.push_back(id(c));
        j["target"] = {{"upper", campaign.target->upper},
                       {"per", campaign.target->per == CriterionPer::flight_hour ? "flight-hour" : "landing"},
                       {"per_landing", target_per_landing(campaign)},
                       {"configurations", configurations}};
    }
    nlohmann::ordered_json strata = nlohmann::ordered_json::array();
    for (const PlannedStratum& s : plan.strata) {
        nlohmann::ordered_json inert = nlohmann::ordered_json::array(), landings_of = nlohmann::ordered_json::object();
        for (const Configuration c : s.inert_in) inert.push_back(id(c));
        for (std::size_t c = 0; c < campaign.configurations.size(); ++c)
            landings_of[id(campaign.configurations[c])] = s.landings_of[c];
        strata.push_back({{"label", s.label}, {"weight", s.weight}, {"runs", s.runs}, {"inert_in", inert},
                          {"landings_of", landings_of}});
    }
    j["strata"] = strata;
    nlohmann::ordered_json per_configuration, per_landing, per_hour, equal_landings;
    for (const ConfigurationPlan& c : plan.configurations) {
        per_configuration[id(c.configuration)] = c.landings;
        per_landing[id(c.configuration)] = c.zero_event_upper_per_landing;
        per_hour[id(c.configuration)] = c.zero_event_upper_per_flight_hour;
        equal_landings[id(c.configuration)] = c.equal_landings;
    }
    j["landings_per_configuration"] = per_configuration;
    j["landings_total"] = plan.landings_total;
    j["zero_event_upper_bound"] = {{"per_landing", per_landing}, {"per_flight_hour", per_hour}};
    if (campaign.target) {
        j["equal_allocation"] = {{"runs_per_stratum", plan.configurations.front().equal_runs_per_stratum},
                                 {"landings_per_configuration", equal_landings}};
    }
    j["estimated_wall_time_s"] = time.seconds;
    nlohmann::ordered_json cores;
    for (const int n : kPlanCoreCounts) cores[std::to_string(n)] = on_cores(time, n);
    j["estimate"] = {{"threads", time.threads},
                     {"sample_landings", time.sample_landings},
                     {"sample_wall_time_s", time.sample_seconds},
                     {"wall_time_s_on_cores", cores}};
    return j;
}

nlohmann::ordered_json subset_plan_json(const Campaign& campaign) {
    const SubsetSettings& s = campaign.settings<SubsetSettings>();
    nlohmann::ordered_json j{{"campaign", campaign.name},
                             {"file", campaign.file},
                             {"mode", mode_name(campaign.mode())},
                             {"samples_per_level", s.samples_per_level},
                             {"level_probability", s.level_probability},
                             {"max_levels", s.max_levels},
                             {"max_landings_per_configuration", subset_max_landings(campaign)},
                             {"levels", "adaptive: about log P / log level_probability, not known in advance"}};
    return j;
}

}  // namespace isbs
