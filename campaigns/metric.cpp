#include "metric.h"

#include <array>
#include <utility>

namespace isbs {
namespace {

struct QuantityName {
    MetricQuantity quantity;
    std::string_view name;  ///< the whole name, or the prefix of a distribution's <name>_<statistic>_<unit>
    std::string_view unit;  ///< distributions: the suffix
};

constexpr std::array kQuantities = {
    QuantityName{MetricQuantity::overrun_probability, "overrun_probability", ""},
    QuantityName{MetricQuantity::failure_overrun_probability, "failure_overrun_probability", ""},
    QuantityName{MetricQuantity::overrun_with_faults_probability, "overrun_with_faults_probability", ""},
    QuantityName{MetricQuantity::performance_overrun_probability, "performance_overrun_probability", ""},
    QuantityName{MetricQuantity::numerical_failures, "numerical_failures", ""},
    QuantityName{MetricQuantity::stop_distance, "stop_distance", "m"},
    QuantityName{MetricQuantity::brake_pressure, "brake_pressure", "pa"},
};

constexpr std::array kStatistics = {
    std::pair{MetricStatistic::mean, std::string_view("mean")}, std::pair{MetricStatistic::sd, std::string_view("sd")},
    std::pair{MetricStatistic::p50, std::string_view("p50")},   std::pair{MetricStatistic::p90, std::string_view("p90")},
    std::pair{MetricStatistic::p95, std::string_view("p95")},   std::pair{MetricStatistic::p99, std::string_view("p99")},
    std::pair{MetricStatistic::p999, std::string_view("p999")}, std::pair{MetricStatistic::max, std::string_view("max")},
    std::pair{MetricStatistic::min, std::string_view("min")},
};

}  // namespace

bool Metric::is_probability() const {
    switch (quantity) {
        case MetricQuantity::overrun_probability:
        case MetricQuantity::failure_overrun_probability:
        case MetricQuantity::overrun_with_faults_probability:
        case MetricQuantity::performance_overrun_probability: return true;
        case MetricQuantity::numerical_failures:
        case MetricQuantity::stop_distance:
        case MetricQuantity::brake_pressure: return false;
    }
    return false;
}

bool Metric::takes_stratum() const {
    return quantity == MetricQuantity::overrun_probability || statistic.has_value();
}

std::optional<Metric> parse_metric(std::string_view name) {
    for (const QuantityName& q : kQuantities) {
        if (q.unit.empty()) {
            if (name == q.name) return Metric{q.quantity, std::nullopt, std::string(name)};
            continue;
        }
        for (const auto& [statistic, statistic_name] : kStatistics)
            if (name == std::string(q.name) + "_" + std::string(statistic_name) + "_" + std::string(q.unit))
                return Metric{q.quantity, statistic, std::string(name)};
    }
    return std::nullopt;
}

const std::string& metric_names() {
    static const std::string names = [] {
        std::string text;
        for (const QuantityName& q : kQuantities) {
            text += text.empty() ? "" : ", ";
            if (q.unit.empty()) {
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
