#pragma once
// What a criterion measures (campaigns/README.md "Criteria"): one name table, parsed
// once when the campaign file is read, so that the statistics switch on types and a
// new metric is one row here.

#include <optional>
#include <string>
#include <string_view>

namespace isbs {

enum class MetricQuantity {
    overrun_probability,              ///< P(overrun)
    failure_overrun_probability,      ///< P(attributable overrun): the failure risk
    overrun_with_faults_probability,  ///< P(overrun, ≥ 1 fault)
    performance_overrun_probability,  ///< P(overrun, no fault)
    numerical_failures,               ///< count of runs whose integration failed
    stop_distance,                    ///< a statistic of the stop distance, m
    brake_pressure,                   ///< a statistic of the median brake pressure, Pa
};

enum class MetricStatistic { mean, sd, p50, p90, p95, p99, p999, max, min };

struct Metric {
    MetricQuantity quantity;
    std::optional<MetricStatistic> statistic;  ///< stop_distance and brake_pressure only
    std::string name;                          ///< as written: stop_distance_p99_m

    bool is_probability() const;
    /// The metrics a `stratum` may restrict: overrun_probability and the distributions.
    bool takes_stratum() const;
};

/// The metric of `name`; nullopt for an unknown one.
std::optional<Metric> parse_metric(std::string_view name);

/// Every metric name, for help and error texts.
const std::string& metric_names();

}  // namespace isbs
