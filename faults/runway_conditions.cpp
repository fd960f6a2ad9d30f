#include "runway_conditions.h"

#include <array>

#include "input_error.h"

namespace isbs {
namespace {

// The shapes (B, C, E) are the usual published dry/wet/snow/ice sets; the peak D is
// scaled so that dry matches the paper's calibration (docs/faults.md, "Runway conditions").
constexpr std::array kConditions = {
    RunwayCondition{"dry", {10, 1.9, 0.232, 0.97}, "dry runway (the paper's calibration)"},
    RunwayCondition{"wet", {12, 2.3, 0.16, 1.0}, "wet runway"},
    RunwayCondition{"snow", {5, 2.0, 0.07, 1.0}, "compacted snow"},
    RunwayCondition{"icy", {4, 2.0, 0.035, 1.0}, "ice"},
};

}  // namespace

std::span<const RunwayCondition> runway_conditions() { return kConditions; }

std::string runway_condition_list() {
    std::string list;
    for (const auto& condition : kConditions) list += (list.empty() ? "" : ", ") + std::string(condition.name);
    return list;
}

const RunwayCondition& require_runway_condition(std::string_view name, const std::string& key) {
    for (const auto& condition : kConditions)
        if (condition.name == name) return condition;
    throw InputError({"", 0, key}, "unknown runway condition '" + std::string(name) + "' (conditions: " +
                                       runway_condition_list() + ")");
}

}  // namespace isbs
