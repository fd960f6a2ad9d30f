#pragma once
// `isbs report DIR`'s whole job: a finished campaign's report.html, junit.xml,
// cutsets.csv and fault_trees.xml rebuilt from its records.bin and the provenance its
// summary.json holds, without re-running it (only the worst runs' traces are
// re-simulated), through the same writer as a run (campaign_files.h).

#include <string>

#include "campaign_files.h"

namespace isbs {

/// Rebuilds the report files in `dir` for `campaign_file` (or, "", the campaign its
/// summary.json names); InputError naming summary.json when it is missing or not one.
/// Returns the campaign with the statistics the files show.
WrittenCampaign report_campaign_folder(const std::string& dir, const std::string& campaign_file);

}  // namespace isbs
