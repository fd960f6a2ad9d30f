#pragma once
// A campaign's optional stopping rules (campaigns/README.md: target_half_width,
// max_wall_time_s) as the engine's check between blocks.

#include <functional>

#include "campaign.h"
#include "checkpoint.h"

namespace isbs {

/// EngineOptions::stop_after_block for `campaign` writing into `checkpoint`: true once
/// its wall time (counted from this call) is spent or every configuration's overrun
/// interval is narrow enough. Empty when the campaign has no stopping rule. Both
/// arguments must outlive the returned function.
std::function<bool(long runs_done)> stopping_rule(const Campaign& campaign, const Checkpoint& checkpoint);

}  // namespace isbs
