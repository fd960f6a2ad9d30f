#pragma once
// The provenance a campaign's summary.json records: the build, the host, and when
// and how it ran.

#include <string>

#include <nlohmann/json.hpp>

#include "summary_json.h"

namespace isbs {

/// The current time as ISO 8601 UTC.
std::string utc_now();

/// The build `version` and `git_commit` (the caller's version header), this compiler
/// and host, and the given run facts.
Provenance make_provenance(const std::string& version, const std::string& git_commit, int threads,
                           const std::string& started_utc, double wall_time_s, bool stopped_early);

/// The provenance a summary.json recorded (its "provenance" object), as it was.
Provenance summary_provenance(const nlohmann::json& provenance);

}  // namespace isbs
