#pragma once
// What a campaign keeps of one run in one configuration, and its result fields as
// doubles (null: NaN); record_codec.h encodes it into the checkpoint's slot.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fault_spec.h"
#include "landing_result.h"

namespace isbs {

/// One campaign fault as drawn for one run.
struct FaultDraw {
    bool present = false;
    double onset_s = 0.0;
    std::array<double, kMaxSeverities> severity{};
    int mode = -1;            ///< sensor faults: index into the catalogue's modes
    double mode_value = 0.0;
};

/// Where a run's fault-free twin comes from (docs/faults.md, "Twins and attributable outcomes").
enum class TwinSource {
    not_needed,        ///< faulty, but provably neither an attributable overrun nor major: not simulated
    self,              ///< no fault acts in this configuration: the run is its own twin
    no_fault_stratum,  ///< stratified: the no-fault stratum's run with the same index
    simulated,         ///< simulated beside the run (monte-carlo and importance modes)
};

/// The same landing (inputs, configuration) without any fault.
struct TwinOutcome {
    TwinSource source = TwinSource::not_needed;
    LandingStatus status = LandingStatus::ok;
    double stop_distance_m = 0.0;   ///< meaningful unless source is not_needed
    long integrator_steps = 0;      ///< simulated twins: what they cost
};

struct RunRecord {
    long run = 0;             ///< index within the stratum
    int stratum = 0;
    int configuration = 0;    ///< index into Campaign::configurations
    double weight = 1.0;      ///< importance-sampling likelihood ratio; 1 otherwise
    std::vector<double> inputs;        ///< per campaign input (runway: category index)
    std::vector<FaultDraw> faults;     ///< per campaign fault
    LandingResult landing;
    std::optional<double> monitor_trip_time_s;
    TwinOutcome twin;
};

/// A per-run result field: its column name, how to read and write it as a double,
/// and which values a record may hold in it.
struct ResultField {
    /// optional: NaN is null; count: a whole number in [0, 9e15] (cast to an integer only then)
    enum class Values { finite, optional_finite, flag, status, count };
    std::string_view name;
    double (*get)(const RunRecord&);
    void (*set)(RunRecord&, double);
    Values values = Values::finite;
};

std::string_view twin_source_name(TwinSource source);

/// The result columns of runs.csv and of the checkpoint, in order.
std::span<const ResultField> result_fields();

}  // namespace isbs
