#pragma once
// `isbs plan --json`: a campaign's plan (campaign_plan.h) and its wall-time estimate
// (wall_time_estimate.h) as one JSON object.

#include <nlohmann/json.hpp>

#include "campaign.h"
#include "campaign_plan.h"
#include "wall_time_estimate.h"

namespace isbs {

nlohmann::ordered_json plan_json(const Campaign& campaign, const CampaignPlan& plan, const WallTimeEstimate& time);

/// A subset campaign's plan: its cost is adaptive, so only the cost of a level and the
/// most it can spend (no timing sample).
nlohmann::ordered_json subset_plan_json(const Campaign& campaign);

}  // namespace isbs
