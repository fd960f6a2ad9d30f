#include "run_options.h"

#include "runway_conditions.h"

namespace isbs {

RunSpec make_run_spec(const Parameters& plant, const std::string& configuration, const std::string& runway,
                      std::span<const std::string> faults) {
    RunSpec spec;
    spec.plant = plant;
    spec.configuration = require_configuration(configuration, "--config");
    if (!runway.empty()) spec.runway = require_runway_condition(runway, "--runway").name;
    for (const auto& text : faults) spec.faults.push_back(parse_fault_spec(text));
    return spec;
}

}  // namespace isbs
