#pragma once
// Risk views of a campaign's runs, per configuration: the exceedance curve of stop
// distance with pointwise confidence bands, the hazard classification against the
// airworthiness bands per flight hour (docs/statistics.md, "Hazard classes per flight hour"), and the brake rules'
// single-failure check (stop distance with any single failure ≤ 2× fault-free).

#include <string>
#include <vector>

#include "campaign_rows.h"

namespace isbs {

struct ExceedancePoint {
    double distance_m;
    ProbabilityEstimate exceedance;   ///< P(stop distance > d), censored runs (no stop) exceeding every d
};

/// P(D > d) on `points` distances from the shortest to the longest real stop, plus the
/// runway length; a censored run's end point is never a grid point.
std::vector<ExceedancePoint> exceedance_curve(const Campaign& campaign, const std::vector<Stratum>& strata,
                                              const Rows& rows, int points);

struct HazardClass {
    std::string name;                 ///< catastrophic, major
    std::string outcome;              ///< what counts, in words
    double band_per_flight_hour;      ///< the airworthiness limit
    ProbabilityEstimate per_landing;  ///< P(attributable outcome)
    double per_flight_hour;           ///< point estimate / flight hours
    double upper_per_flight_hour;     ///< upper bound / flight hours, compared with the band
    bool holds;
};

/// Failure conditions, the outcomes the faults cause (attribution against each run's
/// fault-free twin): an attributable overrun is catastrophic; an attributable stop on
/// the runway beyond major_factor × the twin's distance is major.
std::vector<HazardClass> hazard_classification(const Campaign& campaign, const std::vector<Stratum>& strata,
                                               const Rows& rows, Configuration configuration);

struct SingleFailureCheck {
    std::string fault;
    long runs = 0;                    ///< runs with exactly this fault
    double worst_stop_distance_m = 0;
    double reference_m = 0;           ///< fault-free distance it is compared with
    double worst_ratio = 0;           ///< worst stop distance / reference
    bool worst_censored = false;      ///< the worst run did not stop: its distance and ratio are lower bounds
    bool holds = true;                ///< the worst run stopped, with worst_ratio ≤ 2
    std::string method;
};

/// For every single fault, the worst stop distance against 2× the fault-free one:
/// run by run against its twin where the twin is known, else against the fault-free
/// median (a faulty run whose twin was not needed stopped within major_factor × any
/// twin's distance).
std::vector<SingleFailureCheck> single_failure_checks(const Campaign& campaign, const Rows& rows,
                                                      double fault_free_distance_m);

}  // namespace isbs
