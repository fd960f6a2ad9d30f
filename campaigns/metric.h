#pragma once
// What a criterion measures (campaigns/README.md "Criteria"): one table of metrics,
// each row data (its kind, event, scope or per-run value), parsed once when the
// campaign file is read. The statistics read the row, so a new metric of an existing
// kind is one row in metric.cpp.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isbs {

enum class MetricKind {
    probability,   ///< P(event) per landing over the runs of `scope`, with its interval
    count,         ///< runs whose integration failed
    distribution,  ///< a statistic of a per-run value
    sobol_index,   ///< a Sobol' index of one input on one output (sensitivity mode), with its interval
    /// P̂(overrun, no fault) of subset simulation (mode = "subset"): an estimate with its
    /// coefficient of variation, not a confidence bound
    subset_estimate,
};

/// A Sobol' index's order.
enum class MetricIndex { first, total };

/// A probability's event.
enum class MetricEvent { overrun, attributable_overrun };

/// The fault combinations a probability counts its event in (docs/statistics.md, "The one estimator of P(event)").
enum class MetricScope {
    every,     ///< all runs (narrowed to no-fault by `stratum = "no-fault"`)
    acting,    ///< at least one fault that acts in the configuration: the failure risk
    faulty,    ///< at least one fault
    no_fault,  ///< no fault: the performance risk
};

/// A distribution's per-run value.
enum class MetricValue { stop_distance_m, brake_pressure_median_pa };

enum class MetricStatistic { mean, sd, p50, p90, p95, p99, p999, max, min };

/// One row of the metric table.
struct MetricInfo {
    std::string_view name;  ///< the whole name, or the prefix of a distribution's <name>_<statistic>_<unit>
    std::string_view unit = "";  ///< distributions: the name's suffix
    MetricKind kind;
    MetricEvent event = MetricEvent::overrun;       ///< probabilities
    MetricScope scope = MetricScope::every;         ///< probabilities
    MetricValue value = MetricValue::stop_distance_m;  ///< distributions
    MetricIndex index = MetricIndex::first;            ///< Sobol' indices
};

struct Metric {
    const MetricInfo* info;
    std::optional<MetricStatistic> statistic;  ///< distributions only
    std::string name;                          ///< as written: stop_distance_p99_m

    bool is_probability() const { return info->kind == MetricKind::probability; }
    bool is_sobol_index() const { return info->kind == MetricKind::sobol_index; }
    /// Its limits are probabilities, in [0, 1]: the sampled probabilities and the subset estimate.
    bool is_probability_valued() const { return is_probability() || info->kind == MetricKind::subset_estimate; }
    /// The metrics a `stratum` may restrict: probabilities over every combination, and distributions.
    bool takes_stratum() const;
};

/// The metric of `name`; nullopt for an unknown one.
std::optional<Metric> parse_metric(std::string_view name);

/// The outputs a Sobol' index is of (a criterion's `output`), in report order.
const std::vector<std::string>& sensitivity_output_names();

/// Every metric name, for help and error texts.
const std::string& metric_names();

}  // namespace isbs
