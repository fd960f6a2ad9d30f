#pragma once
// cutsets.csv: the cut sets of every configuration (cut_sets.h), one row each, ranked.

#include <ostream>

#include "campaign_statistics.h"

namespace isbs {

void write_cut_sets_csv(std::ostream& out, const CampaignStatistics& statistics);

}  // namespace isbs
