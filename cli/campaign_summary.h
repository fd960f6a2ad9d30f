#pragma once
// A finished campaign's summary on stdout (from one process or merged shards): each
// configuration's headline numbers, each criterion's verdict, and where the report is.

#include <string>

#include "campaign.h"
#include "campaign_statistics.h"

namespace isbs::cli {

/// Prints the summary of `statistics` (the outputs in `out` show them); returns the
/// exit code: 0 when every criterion holds, else 1.
int print_campaign_summary(const Campaign& campaign, const CampaignStatistics& statistics, const std::string& out);

}  // namespace isbs::cli
