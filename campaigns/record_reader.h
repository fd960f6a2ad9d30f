#pragma once
// Reads a campaign's finished records back in index order: stratum by stratum,
// run by run, configuration by configuration.

#include <functional>

#include "campaign.h"
#include "checkpoint.h"
#include "run_record.h"

namespace isbs {

/// Calls `visit` for every record of runs [0, runs_done) in index order, with the
/// stratified twins filled in from the no-fault stratum; throws
/// std::runtime_error naming the first missing record.
void for_each_record(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done,
                     const std::function<void(const RunRecord&)>& visit);

}  // namespace isbs
