#pragma once
// The files of a finished campaign (from one process or merged shards): runs.csv,
// summary.json, report.html, junit.xml, cutsets.csv and fault_trees.xml, each whole
// or not at all.

#include <string>

#include "campaign.h"
#include "campaign_statistics.h"
#include "checkpoint.h"
#include "subset_campaign.h"
#include "summary_json.h"

namespace isbs {

/// Writes them into `out` from the first `runs_done` progress units of `records`;
/// returns the statistics they show.
CampaignStatistics write_campaign_files(const std::string& out, const Campaign& campaign, const Checkpoint& records,
                                        long runs_done, const Provenance& provenance);

/// A subset campaign's files (summary.json, report.html, junit.xml) into `out` from its
/// outcomes; returns the statistics they show.
CampaignStatistics write_subset_campaign_files(const std::string& out, const Campaign& campaign,
                                               const std::vector<SubsetOutcome>& outcomes, const Provenance& provenance);

}  // namespace isbs
