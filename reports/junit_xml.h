#pragma once
// junit.xml: the campaign's criteria as one JUnit test suite, one test case per
// criterion and configuration, for CI systems; a failing criterion's message gives
// the measured value, the bound compared and the limit.

#include <ostream>

#include "campaign_statistics.h"

namespace isbs {

/// Deterministic: no times or hosts, so that it is the same bytes for the same campaign.
void write_junit_xml(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics);

}  // namespace isbs
