#include "metric.h"

#include <array>
#include <utility>

namespace isbs {
namespace {

constexpr std::array kMetrics = {
    // P(overrun)
    MetricInfo{.name = "overrun_probability", .kind = MetricKind::probability},
    // P(attributable overrun): the failure risk
    MetricInfo{.name = "failure_overrun_probability", .kind = MetricKind::probability,
               .event = MetricEvent::attributable_overrun, .scope = MetricScope::acting},
    // P(overrun, at least one fault)
    MetricInfo{.name = "overrun_with_faults_probability", .kind = MetricKind::probability, .scope = MetricScope::faulty},
    // P(overrun, no fault): the performance risk
    MetricInfo{.name = "performance_overrun_probability", .kind = MetricKind::probability,
               .scope = MetricScope::no_fault},
    // P̂(overrun, no fault) of subset simulation, with its CoV
    MetricInfo{.name = "subset_overrun_probability", .kind = MetricKind::subset_estimate},
    // runs whose integration failed
    MetricInfo{.name = "numerical_failures", .kind = MetricKind::count},
    // statistics of the per-run values
    MetricInfo{.name = "stop_distance", .unit = "m", .kind = MetricKind::distribution,
               .value = MetricValue::stop_distance_m},
    MetricInfo{.name = "brake_pressure", .unit = "pa", .kind = MetricKind::distribution,
               .value = MetricValue::brake_pressure_median_pa},
    // Sobol' indices of a criterion's `input` on its `output` (sensitivity mode)
    MetricInfo{.name = "first_order_index", .kind = MetricKind::sobol_index, .index = MetricIndex::first},
    MetricInfo{.name = "total_index", .kind = MetricKind::sobol_index, .index = MetricIndex::total},
};

constexpr std::array kStatistics = {
    std::pair{MetricStatistic::mean, std::string_view("mean")}, std::pair{MetricStatistic::sd, std::string_view("sd")},
    std::pair{MetricStatistic::p50, std::string_view("p50")},   std::pair{MetricStatistic::p90, std::string_view("p90")},
    std::pair{MetricStatistic::p95, std::string_view("p95")},   std::pair{MetricStatistic::p99, std::string_view("p99")},
    std::pair{MetricStatistic::p999, std::string_view("p999")}, std::pair{MetricStatistic::max, std::string_view("max")},
    std::pair{MetricStatistic::min, std::string_view("min")},
};

}  // namespace

bool Metric::takes_stratum() const {
    return info->kind == MetricKind::distribution ||
           (info->kind == MetricKind::probability && info->scope == MetricScope::every);
}

std::optional<Metric> parse_metric(std::string_view name) {
    for (const MetricInfo& q : kMetrics) {
        if (q.kind != MetricKind::distribution) {
            if (name == q.name) return Metric{&q, std::nullopt, std::string(name)};
            continue;
        }
        for (const auto& [statistic, statistic_name] : kStatistics)
            if (name == std::string(q.name) + "_" + std::string(statistic_name) + "_" + std::string(q.unit))
                return Metric{&q, statistic, std::string(name)};
    }
    return std::nullopt;
}

const std::vector<std::string>& sensitivity_output_names() {
    static const std::vector<std::string> outputs = {"stop_distance_m", "brake_pressure_median_pa", "overrun"};
    return outputs;
}

const std::string& metric_names() {
    static const std::string names = [] {
        std::string text;
        for (const MetricInfo& q : kMetrics) {
            text += text.empty() ? "" : ", ";
            if (q.kind != MetricKind::distribution) {
                text += q.name;
                continue;
            }
            std::string statistics;
            for (const auto& [statistic, statistic_name] : kStatistics)
                statistics += (statistics.empty() ? "" : ",") + std::string(statistic_name);
            text += std::string(q.name) + "_{" + statistics + "}_" + std::string(q.unit);
        }
        return text;
    }();
    return names;
}

}  // namespace isbs
