#include "risk.h"

#include <algorithm>

namespace isbs {

std::vector<ExceedancePoint> exceedance_curve(const Campaign& campaign, const std::vector<Stratum>& strata,
                                              const Rows& rows, double residual, int points) {
    std::vector<ExceedancePoint> curve;
    if (rows.empty()) return curve;
    double shortest = rows.front().stop_distance_m, longest = shortest;
    for (const Row& row : rows) {
        shortest = std::min(shortest, row.stop_distance_m);
        longest = std::max(longest, row.stop_distance_m);
    }
    std::vector<double> distances;
    for (int i = 0; i < points; ++i)
        distances.push_back(shortest + (longest - shortest) * i / std::max(1, points - 1));
    distances.push_back(campaign.runway_length_m);
    std::sort(distances.begin(), distances.end());
    distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
    for (const double d : distances) {
        const auto exceeds = [d](const Row& row) {
            return row.stop_distance_m > d || row.status != LandingStatus::ok;
        };
        curve.push_back({d, event_probability(campaign, strata, rows, campaign.confidence, residual, exceeds,
                                              [](const Row&) { return true; }, true)});
    }
    return curve;
}

std::vector<HazardClass> hazard_classification(const Campaign& campaign, const std::vector<Stratum>& strata,
                                               const Rows& rows, double residual, double fault_free_distance_m) {
    const auto faulty = [](const Row& row) { return row.fault_mask != 0; };
    const double major_limit_m = campaign.major_factor * fault_free_distance_m;
    const auto classify = [&](std::string name, std::string outcome, double band, const RowPredicate& event) {
        HazardClass h{std::move(name), std::move(outcome), band, {}, 0, 0, true};
        h.per_landing = event_probability(campaign, strata, rows, campaign.confidence, residual, event, faulty, true);
        h.per_flight_hour = h.per_landing.probability / campaign.flight_hours;
        h.upper_per_flight_hour = h.per_landing.ci_high / campaign.flight_hours;
        h.holds = h.upper_per_flight_hour <= band;
        return h;
    };
    return {
        classify("catastrophic", "overrun of the runway available", 1e-9, [](const Row& row) { return row.overrun; }),
        classify("major", "stop beyond " + std::to_string(campaign.major_factor).substr(0, 4) +
                              "x the fault-free distance, on the runway",
                 1e-5, [&](const Row& row) { return !row.overrun && row.stop_distance_m > major_limit_m; }),
    };
}

std::vector<SingleFailureCheck> single_failure_checks(const Campaign& campaign, const Rows& rows,
                                                      double fault_free_distance_m) {
    std::vector<SingleFailureCheck> checks;
    const bool paired = campaign.mode == CampaignMode::stratified;
    for (std::size_t f = 0; f < campaign.faults.size(); ++f) {
        SingleFailureCheck check;
        check.fault = campaign.faults[f].name;
        check.reference_m = fault_free_distance_m;
        check.method = paired ? "run by run against the same landing without faults"
                              : "against the fault-free median stop distance";
        const std::uint64_t only_this = std::uint64_t{1} << f;
        for (const Row& row : rows) {
            if (row.fault_mask != only_this) continue;
            ++check.runs;
            double reference = fault_free_distance_m;
            // Stratum 0 is no-fault, first in the rows: its run k is this landing without the fault.
            if (paired) reference = rows[static_cast<std::size_t>(row.run)].stop_distance_m;
            const double ratio = row.stop_distance_m / reference;
            if (ratio > check.worst_ratio) {
                check.worst_ratio = ratio;
                check.worst_stop_distance_m = row.stop_distance_m;
                check.reference_m = reference;
            }
        }
        check.holds = check.worst_ratio <= 2.0;
        checks.push_back(check);
    }
    return checks;
}

}  // namespace isbs
