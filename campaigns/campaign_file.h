#pragma once
// Campaign files (TOML; campaigns/README.md documents every key). Validation is
// strict and two-stage: first the shape (known tables and keys, types), then the
// meaning (ranges, distributions, parameter keys, fault ids, severities,
// configurations, criteria). Every error names the file, line and key and the
// allowed values, as an InputError.

#include <string>

#include "campaign.h"

namespace isbs {

/// Reads and validates a campaign file.
Campaign load_campaign(const std::string& path);

/// Validates campaign TOML text; `path` names it in messages and anchors a relative
/// scenario path, and must be valid UTF-8 (the outputs record it: json_text.h).
Campaign parse_campaign(const std::string& text, const std::string& path);

/// InputError unless the campaign records runs (every mode but "subset"), as the commands
/// that read or replay its records need (`command` names one in the message).
void require_recorded_runs(const Campaign& campaign, const std::string& command);

}  // namespace isbs
