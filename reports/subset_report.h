#pragma once
// The subset simulation section of a subset campaign's report.html: per configuration
// the estimate P̂(overrun, no fault), its coefficient of variation, the landings spent
// and what plain Monte Carlo would spend for the same CoV, and a table of the levels
// (threshold b_ℓ, conditional probability p̂_ℓ, its CoV δ_ℓ, P̂(stop ≥ b_ℓ) = Π p̂).

#include <ostream>

#include "campaign.h"
#include "campaign_statistics.h"

namespace isbs {

void write_subset_section(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics);

}  // namespace isbs
