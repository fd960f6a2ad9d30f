#pragma once
// The report's sensitivity section (mode = "sensitivity"): per configuration and
// output, the Sobol' indices of every uncertain input with their bootstrap intervals,
// the inputs that explain most of the variance, and a bar plot of first-order and
// total indices.

#include <ostream>

#include "campaign_statistics.h"

namespace isbs {

void write_sensitivity_section(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics);

}  // namespace isbs
