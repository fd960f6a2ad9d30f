#pragma once
// The per-landing result as the JSON object `isbs simulate --json` prints (and
// `isbs.simulate` returns in Python).

#include <string>

#include <nlohmann/json.hpp>

#include "landing_result.h"
#include "run.h"

namespace isbs {

nlohmann::ordered_json landing_json(const std::string& scenario, const LandingResult& result);

/// landing_json plus the run's configuration, runway, faults (as given) and monitor trip time.
nlohmann::ordered_json run_json(const std::string& scenario, const RunSpec& spec, const RunOutcome& outcome);

}  // namespace isbs
