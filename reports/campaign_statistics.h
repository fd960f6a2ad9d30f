#pragma once
// The statistics of a finished campaign, per configuration
// (docs/statistics.md): stop-distance and brake-pressure distributions, overrun,
// performance-risk and failure-risk probabilities with valid intervals, the per-fault
// breakdown, the strata, paired comparisons between configurations, and the
// criteria. Everything is reduced in run-index order, so it never depends on the
// thread count.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "campaign.h"
#include "campaign_rows.h"
#include "record_store.h"
#include "cut_sets.h"
#include "intervals.h"
#include "risk.h"
#include "sensitivity_analysis.h"
#include "strata.h"
#include "subset_estimate.h"

namespace isbs {

/// Statistics over runs; runs that did not stop (censored) are counted in every one
/// at the distance where they ended, a lower bound of their stop distance. A statistic
/// at or beyond the first censored value is therefore itself only a lower bound.
struct DistributionSummary {
    long n = 0;
    double mean = 0, sd = 0, p50 = 0, p90 = 0, p95 = 0, p99 = 0, p999 = 0, max = 0, min = 0;
    long censored = 0;                ///< runs without a stop among the n
    double censored_from = std::numeric_limits<double>::infinity();  ///< the smallest censored value
    /// True when `statistic` (one of this summary's order statistics) is a lower bound.
    bool is_censored(double statistic) const { return statistic >= censored_from; }
    /// With censored runs the mean is a lower bound and the sd is no measure of spread.
    bool moments_censored() const { return censored > 0; }
};


struct FaultBreakdown {
    std::string fault;
    bool acts = true;         ///< false: inert in this configuration (a component it does not have)
    long runs_with = 0;       ///< runs in which it was present
    long overruns = 0;
    long attributable_overruns = 0;
    ProbabilityEstimate conditional;  ///< P(overrun | present), Clopper–Pearson on those runs
    ProbabilityEstimate attributable_conditional;  ///< P(attributable overrun | present)
};

struct StratumSummary {
    std::string label;
    double weight = 0;
    long runs = 0;
    long overruns = 0;
    long attributable_overruns = 0;
    ProbabilityEstimate conditional;  ///< P(overrun | this combination)
    /// P(attributable overrun | this combination): exactly [0, 0] when inert
    ProbabilityEstimate attributable_conditional;
    /// "" when its landings were simulated in this configuration; else the stratum they
    /// are (its faults that act here): "no-fault" when none acts, the stratum then
    /// inert in this configuration, a structural zero.
    std::string landings_of;
    bool inert() const { return landings_of == "no-fault"; }
};

/// The twins behind the attributable outcomes, and what the simulated ones cost.
struct TwinCounts {
    long self = 0;              ///< runs without a fault acting: their own twin
    long no_fault_stratum = 0;  ///< stratified: the no-fault stratum's run
    long simulated = 0;         ///< simulated beside their run
    long not_needed = 0;        ///< faulty runs that provably needed none
    long simulated_steps = 0;   ///< integrator steps of the simulated twins
    long run_steps = 0;         ///< integrator steps of the runs themselves
};

struct ConfigurationStatistics {
    Configuration configuration;
    long runs = 0, stopped = 0, not_stopped = 0, overrun_terminated = 0, numerical_failures = 0;
    std::vector<long> numerical_failure_runs;   ///< run indices (first 100)
    DistributionSummary stop_distance_m;
    DistributionSummary brake_pressure_median_pa;
    DistributionSummary no_fault_stop_distance_m;
    DistributionSummary no_fault_brake_pressure_median_pa;
    ProbabilityEstimate overrun;                ///< P(overrun)
    ProbabilityEstimate performance_overrun;    ///< P(overrun, no fault)
    ProbabilityEstimate failure_overrun;        ///< P(attributable overrun): the failure risk
    ProbabilityEstimate overrun_with_faults;    ///< P(overrun, at least one fault), what a crew would see
    TwinCounts twins;
    FailureCutSets cut_sets;
    std::vector<FaultBreakdown> faults;
    std::vector<StratumSummary> strata;         ///< stratified mode
    double fault_free_distance_m = 0;           ///< the no-fault median stop distance
    std::vector<ExceedancePoint> exceedance;    ///< P(stop distance > d)
    std::vector<HazardClass> hazards;
    std::vector<SingleFailureCheck> single_failures;
    /// Sensitivity mode: the Sobol' indices of each output. The statistics above are then
    /// of the blocks A and B only (2N independent runs; the A_B rows repeat their inputs).
    std::vector<OutputSensitivity> sensitivity;
    /// mode = "subset": P̂(overrun, no fault) with its CoV (then `runs` counts its landings
    /// and `numerical_failures` theirs; the sampled statistics above are empty)
    std::optional<SubsetEstimate> subset;
};

/// Stratified mode: one stratum's mean a − b, given exactly its faults.
struct StratumDifference {
    std::string stratum;                        ///< its label
    MeanInterval stop_distance_difference_m;    ///< Student-t over its runs; NaN bounds below two
};

struct PairedComparison {
    Configuration a, b;
    MeanInterval stop_distance_difference_m;    ///< a − b over the landings the campaign stands for
    std::vector<StratumDifference> strata;      ///< stratified: what B buys given each stratum's faults
    long only_a_overruns = 0, only_b_overruns = 0;
    double mcnemar_p = 1;
};

struct CriterionResult {
    const Criterion* criterion = nullptr;
    Configuration configuration = Configuration::isbs;
    double value = 0.0;       ///< the metric (per landing or per flight hour)
    std::optional<double> bound{};  ///< the interval bound compared with the limit (probabilities)
    bool holds = true;
    std::string undefined{};  ///< why the value is undefined (then it fails), e.g. "no runs in stratum no-fault"
    /// A subset estimate's CoV δ: `value` is then P̂ and `bound` the P̂ (1 ± 2δ) compared
    /// (subset_statistics.h), an estimate's margin and not a confidence bound.
    std::optional<double> cov{};
};

struct CampaignStatistics {
    long runs_done = 0;
    double residual_mass = 0;
    std::vector<ConfigurationStatistics> configurations;
    std::vector<PairedComparison> comparisons;
    std::vector<CriterionResult> criteria;
    bool all_criteria_hold = true;
};

/// Computes everything from the rows of progress units [0, runs_done) (read_rows).
CampaignStatistics campaign_statistics(const Campaign& campaign, const std::vector<Rows>& rows, long runs_done);

/// The stopping rule's question after each block: the overrun probability's interval
/// half-width so far, the widest over the configurations (the same estimator as
/// ConfigurationStatistics::overrun). Each call reads only the rows the blocks since the
/// last call added, into mergeable tallies (EventTally).
class OverrunHalfWidth {
public:
    explicit OverrunHalfWidth(const Campaign& campaign);
    /// After `runs_done` progress units are in `store` (never fewer than at the last call).
    double after(const RecordStore& store, long runs_done);

private:
    const Campaign& campaign_;
    std::vector<Stratum> strata_;
    std::vector<EventTally> tallies_;  ///< per configuration
    long units_read_ = 0;
};

}  // namespace isbs
