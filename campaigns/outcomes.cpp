#include "outcomes.h"

namespace isbs {

bool is_overrun(const Campaign& campaign, const RunRecord& record) {
    return !record.landing.stopped || record.landing.stop_distance_m > campaign.runway_length_m;
}

bool has_active_fault(const Campaign& campaign, const RunRecord& record) {
    const Configuration configuration = campaign.configurations[static_cast<std::size_t>(record.configuration)];
    for (std::size_t f = 0; f < record.faults.size(); ++f)
        if (record.faults[f].present && fault_acts_in(campaign.faults[f].kind, configuration)) return true;
    return false;
}

bool twin_overran(const Campaign& campaign, const TwinOutcome& twin) {
    switch (twin.status) {
        case LandingStatus::ok: return twin.stop_distance_m > campaign.runway_length_m;
        case LandingStatus::overrun:
        case LandingStatus::not_stopped: return true;
        case LandingStatus::numerical_failure: return false;
    }
    return true;
}

Attribution attribution(const Campaign& campaign, const RunRecord& record) {
    if (record.twin.source == TwinSource::self || record.twin.source == TwinSource::not_needed)
        return Attribution::none;
    const bool twin_over = twin_overran(campaign, record.twin);
    if (is_overrun(campaign, record)) return twin_over ? Attribution::none : Attribution::overrun;
    const bool twin_stopped = record.twin.status == LandingStatus::ok && !twin_over;
    return twin_stopped && record.landing.stop_distance_m > campaign.major_factor * record.twin.stop_distance_m
               ? Attribution::major
               : Attribution::none;
}

std::string_view attribution_name(Attribution attribution) {
    switch (attribution) {
        case Attribution::none: return "";
        case Attribution::overrun: return "overrun";
        case Attribution::major: return "major";
    }
    return "?";
}

bool needs_simulated_twin(const Campaign& campaign, const RunRecord& record, double twin_stop_bound_m) {
    return is_overrun(campaign, record) || record.landing.stop_distance_m > campaign.major_factor * twin_stop_bound_m;
}

}  // namespace isbs
