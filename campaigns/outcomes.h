#pragma once
// What a run's outcome means for the campaign (docs/faults.md, "Twins and
// attributable outcomes"): overrun or not, and whether its faults *caused* it — compared with
// its twin, the same landing (same inputs, same configuration) without any fault.

#include "campaign.h"
#include "run_record.h"

namespace isbs {

/// True when the record counts as an overrun: it did not stop (overrun, t_max or a
/// numerical failure, all read conservatively) or stopped past the runway's end.
bool is_overrun(const Campaign& campaign, const RunRecord& record);

/// True when some fault present in the record acts in its configuration
/// (fault_acts_in); a run without one is its own twin.
bool has_active_fault(const Campaign& campaign, const RunRecord& record);

/// The twin overran: it ended past the runway, at t_max, or stopped beyond the runway's
/// end. A twin whose integration failed is not read as an overrun, so that its faulty
/// run's overrun counts as attributable (the conservative reading).
bool twin_overran(const Campaign& campaign, const TwinOutcome& twin);

enum class Attribution {
    none,
    overrun,  ///< the run overran and its twin did not
    major,    ///< the run stopped on the runway beyond major_factor × its twin's stop distance
};

/// The run's attributable outcome; `none` for a run that is its own twin.
Attribution attribution(const Campaign& campaign, const RunRecord& record);

std::string_view attribution_name(Attribution attribution);  ///< "", "overrun", "major"

/// Whether a faulty run (monte-carlo and importance modes) needs its twin simulated:
/// it overran, or it stopped beyond major_factor × `twin_stop_bound_m`, a lower bound
/// on the twin's stop distance (stop_distance_lower_bound_m). Otherwise its
/// attribution is `none` whatever the twin does.
bool needs_simulated_twin(const Campaign& campaign, const RunRecord& record, double twin_stop_bound_m);

}  // namespace isbs
