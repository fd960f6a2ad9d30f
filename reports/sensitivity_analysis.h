#pragma once
// The Sobol' indices of a sensitivity campaign (mode = "sensitivity"): for each output
// a landing gives, the first-order (Martinez) and total (Jansen) index of every
// uncertain draw (sample_design.h), with percentile-bootstrap intervals over the base
// rows (sobol_indices.h), read from the pick-freeze design's N (d + 2) runs of one
// configuration. Outputs:
//   stop_distance_m           where the run stopped, or, for a run that did not stop,
//                             where it ended (a lower bound of its stop distance);
//   brake_pressure_median_pa  undefined when a run never used anti-skid (no value);
//   overrun                   the indicator 1[overrun], whose variance is P(1 − P).

#include <string>
#include <vector>

#include "campaign.h"
#include "campaign_rows.h"
#include "sobol_indices.h"

namespace isbs {

struct OutputSensitivity {
    std::string output;                         ///< one of sensitivity_output_names() (metric.h)
    std::vector<SobolIndexEstimate> indices;    ///< per uncertain draw, in uncertain_draw_labels order
    double variance = 0;                        ///< of the output over the A rows
    std::string undefined;                      ///< why there are no indices ("" when there are)
};

/// The indices of every output from one configuration's rows (in run order) after
/// `runs_done` runs; each output's `undefined` says why when the design is unfinished or
/// the output is constant or missing somewhere.
std::vector<OutputSensitivity> sensitivity_analysis(const Campaign& campaign, const Rows& rows, long runs_done);

}  // namespace isbs
