#include "risk.h"

#include <algorithm>
#include <cmath>

#include "text.h"

namespace isbs {

std::vector<ExceedancePoint> exceedance_curve(const Campaign& campaign, const std::vector<Stratum>& strata,
                                              const Rows& rows, int points) {
    std::vector<ExceedancePoint> curve;
    std::vector<double> distances{campaign.runway_length_m};
    const auto stop = std::find_if(rows.begin(), rows.end(), [](const Row& row) { return !row.censored; });
    if (stop != rows.end()) {
        double shortest = stop->stop_distance_m, longest = shortest;
        for (const Row& row : rows) {
            if (row.censored) continue;
            shortest = std::min(shortest, row.stop_distance_m);
            longest = std::max(longest, row.stop_distance_m);
        }
        for (int i = 0; i < points; ++i)
            distances.push_back(shortest + (longest - shortest) * i / std::max(1, points - 1));
    }
    std::sort(distances.begin(), distances.end());
    distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
    for (const double d : distances) {
        const auto exceeds = [d](const Row& row) { return row.censored || row.stop_distance_m > d; };
        curve.push_back({d, event_probability(campaign, strata, rows, campaign.confidence, exceeds, every_combination())});
    }
    return curve;
}

std::vector<HazardClass> hazard_classification(const Campaign& campaign, const std::vector<Stratum>& strata,
                                               const Rows& rows, Configuration configuration) {
    const CombinationScope acting = acting_combinations(campaign, configuration);
    const auto classify = [&](std::string name, std::string outcome, double band, Attribution attributed) {
        HazardClass h{std::move(name), std::move(outcome), band, {}, 0, 0, true};
        h.per_landing = event_probability(campaign, strata, rows, campaign.confidence,
                                          [attributed](const Row& row) { return row.attribution == attributed; }, acting);
        h.per_flight_hour = h.per_landing.probability / campaign.flight_hours;
        h.upper_per_flight_hour = h.per_landing.ci_high / campaign.flight_hours;
        h.holds = h.upper_per_flight_hour <= band;
        return h;
    };
    const std::string factor = significant_text(campaign.major_factor, 6);
    return {
        classify("catastrophic", "overrun of the runway available that the fault-free twin does not have", 1e-9,
                 Attribution::overrun),
        classify("major", std::string("stop on the runway beyond ") + factor + "x the fault-free twin's distance", 1e-5,
                 Attribution::major),
    };
}

std::vector<SingleFailureCheck> single_failure_checks(const Campaign& campaign, const Rows& rows,
                                                      double fault_free_distance_m) {
    std::vector<SingleFailureCheck> checks;
    const bool paired = campaign.in_mode<StratifiedSettings>();
    for (std::size_t f = 0; f < campaign.faults.size(); ++f) {
        SingleFailureCheck check;
        check.fault = campaign.faults[f].name;
        check.reference_m = fault_free_distance_m;
        check.method = paired ? "run by run against its fault-free twin"
                              : "against its fault-free twin where the twin was needed, else the fault-free median";
        const std::uint64_t only_this = std::uint64_t{1} << f;
        for (const Row& row : rows) {
            if (row.fault_mask != only_this) continue;
            ++check.runs;
            const double reference = std::isnan(row.twin_stop_distance_m) ? fault_free_distance_m : row.twin_stop_distance_m;
            const double ratio = row.stop_distance_m / reference;
            // A run that did not stop is worse than any stop, whatever its end point.
            const bool worse = row.censored != check.worst_censored ? row.censored : ratio > check.worst_ratio;
            if (worse) {
                check.worst_ratio = ratio;
                check.worst_stop_distance_m = row.stop_distance_m;
                check.reference_m = reference;
                check.worst_censored = row.censored;
            }
        }
        check.holds = !check.worst_censored && check.worst_ratio <= 2.0;
        checks.push_back(check);
    }
    return checks;
}

}  // namespace isbs
