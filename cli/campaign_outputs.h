#pragma once
// The outputs of a finished campaign (from one process or merged shards): its files
// (reports/campaign_files.h) and the summary on stdout. Returns the exit code: 0 when
// every criterion holds, else 1.

#include <string>

#include "campaign.h"
#include "checkpoint.h"
#include "subset_campaign.h"
#include "summary_json.h"

namespace isbs::cli {

int write_campaign_outputs(const std::string& out, const Campaign& campaign, const Checkpoint& records, long runs_done,
                           const Provenance& provenance);

/// The same for a subset campaign (mode = "subset") from its outcomes.
int write_subset_campaign_outputs(const std::string& out, const Campaign& campaign,
                                  const std::vector<SubsetOutcome>& outcomes, const Provenance& provenance);

}  // namespace isbs::cli
