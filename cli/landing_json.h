#pragma once
// The per-landing result as the JSON object `isbs simulate --json` prints.

#include <string>

#include <nlohmann/json.hpp>

#include "landing_result.h"

namespace isbs::cli {

nlohmann::ordered_json landing_json(const std::string& scenario, const LandingResult& result);

}  // namespace isbs::cli
