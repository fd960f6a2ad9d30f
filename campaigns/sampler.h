#pragma once
// Run k's random inputs as a pure function of (campaign seed, k): each uncertain
// input and each fault's presence, onset, severities and sensor mode is its
// distribution's quantile at one uniform of the run (sample_design.h: by default
// its own counter-based stream, so that adding an input or a fault leaves every
// other draw of run k unchanged). A stratum forces its faults present and the
// others absent; onsets and severities are still drawn.

#include <vector>

#include "campaign.h"
#include "run.h"
#include "run_record.h"
#include "sample_design.h"
#include "strata.h"

namespace isbs {

/// Stream names: "input:<key>", "fault:<name>:present", "fault:<name>:onset",
/// "fault:<name>:<parameter>", "fault:<name>:mode".
struct SampledRun {
    double weight = 1.0;                ///< likelihood ratio Π p/q (importance), else 1
    std::vector<double> inputs;         ///< per campaign input (runway: category index)
    std::vector<FaultDraw> faults;      ///< per campaign fault
    RunSpec spec;                       ///< the plant, runway and present faults (configuration unset)
    std::vector<double> uniforms;       ///< u_i of each draw (sample_design.h)
    std::vector<double> design_scratch;
};

/// Sets one input of `spec` from its uniform u in (0, 1), by its quantile function (the
/// runway: the category of u, CategoricalDistribution::category); returns its value as recorded in
/// SampledRun::inputs (the runway: the category index).
double set_input(const CampaignInput& input, double u, RunSpec& spec);

class RunSampler {
public:
    explicit RunSampler(const Campaign& campaign);

    /// Draws run `run` of `stratum` into `out` (reusing its storage).
    void sample(const Stratum& stratum, long run, SampledRun& out) const;

private:
    const Campaign& campaign_;
    RunUniforms uniforms_;
    std::vector<double> sampling_probability_;  ///< per fault: q_i in importance mode, p_i otherwise
};

}  // namespace isbs
