#pragma once
// A campaign as validated data (docs/faults.md, "Campaigns"; its keys in
// campaigns/README.md): the scenario and configurations, how many landings, the
// uncertain inputs, the faults with their probabilities, onsets and severities,
// the runway available, the estimation mode and the criteria.

#include <optional>
#include <string>
#include <vector>

#include "configurations.h"
#include "distribution.h"
#include "fault_catalogue.h"
#include "metric.h"
#include "mode_settings.h"
#include "scenario.h"
#include "subset_simulation.h"

namespace isbs {

enum class CriterionPer { landing, flight_hour };

/// How many runs each stratum gets (stratified mode): `runs` each, or as few in total as
/// reach a zero-event upper bound on the failure risk (allocation.h).
enum class RunAllocation { equal, target };

/// The bound a target allocation is sized for: the failure risk's upper bound if no
/// attributable event occurs, in every configuration listed.
struct AllocationTarget {
    double upper = 0;                           ///< per `per`
    CriterionPer per = CriterionPer::landing;
    std::vector<Configuration> configurations;  ///< where it must be reached (default: all of the campaign's)
};

/// One uncertain input: a parameter key of the table, or `runway` (categorical).
struct CampaignInput {
    std::string key;                 ///< parameter key, or "runway"
    Distribution distribution;
    bool is_runway() const { return key == "runway"; }
    /// A runway input's conditions (parsing rejects any other distribution for it).
    const CategoricalDistribution& runway_conditions() const { return std::get<CategoricalDistribution>(distribution); }
};

/// A distribution or fixed value of one fault parameter (a severity, or a sensor's `value`).
struct FaultParameterDraw {
    std::string key;
    Distribution distribution;
};

/// Fault combinations are 64-bit masks (bit i: campaign fault i).
inline constexpr std::size_t kMaxCampaignFaults = 64;

/// The smallest non-zero fault probability per landing a campaign takes: twenty orders
/// below the rarest rates a safety assessment uses (1e-9 per flight hour for a
/// catastrophic condition, about 1e-12 for its rarest parts), and far enough above the
/// subnormal doubles (< 2.2e-308) that a product of ten such probabilities, and a
/// cut set's contribution w k/n, stay normal numbers with their full precision.
inline constexpr double kMinFaultProbability = 1e-30;

struct CampaignFault {
    FaultKind kind;
    std::string name;                ///< id, or id#n for the n-th entry of the same id (n ≥ 2)
    double probability;              ///< per landing: 0 or in [kMinFaultProbability, 1]
    Distribution onset_s;            ///< fixed 0 when not given
    std::vector<FaultParameterDraw> parameters;
    CategoricalDistribution mode;    ///< sensor faults: over mode names (fixed mode: one name); others: none
};

/// The runs a criterion's statistic is taken over, as `stratum = "all"` or `"no-fault"`
/// names them: every run, or only the runs in which no fault is present.
enum class CriterionStratum { all, no_fault };

struct Criterion {
    std::string name;
    Metric metric;
    std::string input;               ///< sensitivity indices: the draw's label (sample_design.h)
    std::string output;              ///< sensitivity indices: stop_distance_m, brake_pressure_median_pa or overrun
    CriterionPer per = CriterionPer::landing;
    std::optional<double> max;
    std::optional<double> min;
    double confidence;
    std::optional<CriterionStratum> stratum;  ///< as given; not given = all runs
    std::optional<Configuration> configuration;  ///< nullopt: must hold in every configuration
    int line = 0;                    ///< where it was declared
};

struct Campaign {
    std::string file;                ///< the campaign file as given
    std::string file_hash;           ///< FNV-1a of its bytes, hex
    std::string name;
    Scenario scenario;               ///< with [set] applied (the nominal model)
    std::vector<Configuration> configurations;
    /// Runs per configuration (the largest stratum's when stratified): the campaign's
    /// progress unit, in which blocks, shards and stopping rules count (record_layout.h).
    long runs = 0;
    RunAllocation allocation = RunAllocation::equal;
    std::optional<AllocationTarget> target;     ///< allocation = "target"
    long min_runs = 1, max_runs = 100000000;    ///< per stratum, allocation = "target"
    std::vector<long> stratum_runs;             ///< n_s, in campaign_strata order (set from the allocation)
    unsigned long long seed = 0;
    double runway_length_m = 0;
    double overrun_margin_m = 0;     ///< a run ends once it is this far past the runway end
    ModeSettings mode_settings;      ///< the mode and its settings (subset: its seed is `seed`)
    double flight_hours = 2;         ///< flight hours per landing
    double major_factor = 1.5;       ///< a stop beyond this × the fault-free distance is a major failure condition
    double confidence = 0.95;
    std::optional<double> target_half_width;   ///< stop when the overrun interval is this narrow
    std::optional<double> max_wall_time_s;     ///< stop after this long (then not reproducible)
    std::vector<CampaignInput> inputs;
    std::vector<CampaignFault> faults;
    std::vector<Criterion> criteria;

    CampaignMode mode() const { return mode_of(mode_settings); }
    /// The campaign is in the mode whose settings are `Settings`.
    template <class Settings>
    bool in_mode() const { return std::holds_alternative<Settings>(mode_settings); }
    /// The settings of mode `Settings`, or nullptr in another mode.
    template <class Settings>
    const Settings* settings_if() const { return std::get_if<Settings>(&mode_settings); }
    /// The settings of mode `Settings`, which must be the campaign's.
    template <class Settings>
    const Settings& settings() const { return std::get<Settings>(mode_settings); }

    /// Faults drawn at their own probabilities and every run weighing the same
    /// (monte-carlo and sensitivity modes): the rows are a plain sample.
    bool plain_sampling() const {
        return in_mode<MonteCarloSettings>() || in_mode<SensitivitySettings>();
    }
    /// An lhs or sobol design: intervals come from its independent replicates.
    bool replicated_design() const {
        const auto* monte_carlo = settings_if<MonteCarloSettings>();
        return monte_carlo && monte_carlo->design != SampleDesign::random;
    }
    /// The replicates of a replicated design.
    int replicates() const { return settings<MonteCarloSettings>().replicates; }
    /// The replicate run k belongs to (replicated designs: runs / replicates runs each).
    int replicate_of(long run) const { return static_cast<int>(run / (runs / replicates())); }
};

std::string_view mode_name(CampaignMode mode);
/// "all" or "no-fault", as the campaign file and the reports spell it.
std::string_view criterion_stratum_name(CriterionStratum stratum);
std::string_view design_name(SampleDesign design);

}  // namespace isbs
