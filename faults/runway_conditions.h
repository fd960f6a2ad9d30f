#pragma once
// Runway conditions (docs/faults.md, "Runway conditions"): each sets the plant's magic-formula
// coefficients; the controller keeps assuming the scenario's nominal runway.

#include <span>
#include <string>
#include <string_view>

#include "parameters.h"

namespace isbs {

struct RunwayCondition {
    std::string_view name;
    TyreRunway coefficients;
    std::string_view doc;
};

std::span<const RunwayCondition> runway_conditions();

/// The condition called `name`; InputError (key `key`) listing the valid names otherwise.
const RunwayCondition& require_runway_condition(std::string_view name, const std::string& key);

/// The names, comma-separated.
std::string runway_condition_list();

}  // namespace isbs
