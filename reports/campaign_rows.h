#pragma once
// The per-run values the campaign statistics need, read once from the checkpoint in
// index order, and the one estimator of P(event) that every probability in the
// reports goes through (docs/statistics.md): Clopper–Pearson in plain Monte Carlo; the
// Bonferroni-combined stratified bound over strata (stratified mode) or over fault
// combinations (importance sampling), plus the mass of the combinations in scope
// that were never sampled.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign.h"
#include "record_store.h"
#include "run_record.h"
#include "intervals.h"
#include "landing_result.h"
#include "outcomes.h"
#include "strata.h"

namespace isbs {

struct ProbabilityEstimate {
    double probability = 0;   ///< point estimate per landing
    double ci_low = 0, ci_high = 1;
    double confidence = 0.95;
    long events = 0;          ///< events counted (unweighted)
    long trials = 0;
    std::string method;       ///< how the interval was made
    std::optional<double> weighted_estimate;       ///< importance sampling: Σ L 1[event] / n
    std::optional<double> effective_sample_size;
};

/// What the statistics need of one record.
struct Row {
    int stratum;
    long run;
    double weight;                    ///< importance likelihood ratio (1 otherwise)
    double stop_distance_m;           ///< where it stopped, or (censored) where it ended
    double brake_pressure_median_pa;  ///< NaN when anti-skid never ran
    bool overrun;
    bool censored;                    ///< did not stop: the true stop distance is beyond stop_distance_m
    Attribution attribution;          ///< what its faults caused, against its twin
    TwinSource twin_source;
    double twin_stop_distance_m;      ///< NaN when the twin was not needed
    long twin_integrator_steps;       ///< simulated twins
    long integrator_steps;
    std::uint64_t fault_mask;         ///< bit i: campaign fault i present
    LandingStatus status;
};

using Rows = std::vector<Row>;
using RowPredicate = std::function<bool(const Row&)>;

/// The rows of every configuration, in index order: of progress units [units_begin,
/// units_end), or all done after `runs_done` units. Each record is decoded once;
/// `each_record`, when given, sees it too (runs.csv is written in the same pass).
std::vector<Rows> read_rows(const Campaign& campaign, const RecordStore& store, long units_begin, long units_end,
                            const std::function<void(const RunRecord&)>& each_record = nullptr);
std::vector<Rows> read_rows(const Campaign& campaign, const RecordStore& store, long runs_done,
                            const std::function<void(const RunRecord&)>& each_record = nullptr);

/// Statistical weight of each row: w_s / n_s (stratified), L / n (importance), 1 / n.
std::vector<double> row_weights(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                long runs_done);

/// The fault combinations an event can occur in. In every other combination it is
/// exactly 0 by construction (a fact, not a sample): those take no share of α and
/// add nothing to a bound.
struct CombinationScope {
    bool no_fault = true;          ///< the combination without faults
    std::uint64_t faults = ~std::uint64_t{0};  ///< a faulty combination is in scope when it holds one of these
    bool contains(std::uint64_t mask) const { return mask == 0 ? no_fault : (mask & faults) != 0; }
};

CombinationScope every_combination();
CombinationScope no_fault_combination();
CombinationScope faulty_combinations();
/// The combinations with at least one fault that acts in `configuration`: where an
/// attributable outcome can happen.
CombinationScope acting_combinations(const Campaign& campaign, Configuration configuration);

/// One fault combination of the rows, with its exact weight and its counts.
struct CombinationCount {
    std::uint64_t mask;
    double weight;            ///< P(exactly this combination)
    long events;
    long trials;
};

/// The counts of one event by fault combination in scope: the strata (stratified mode,
/// every one in scope, also without runs), or the combinations the rows hold, by mask
/// (the other modes), and by replicate under an lhs or sobol design. Rows can be added block by block (the stopping rule adds each
/// block's, in O(block)); the counts are integers, the same however the rows came.
class EventTally {
public:
    EventTally(const Campaign& campaign, const std::vector<Stratum>& strata, RowPredicate event,
               CombinationScope scope);

    void add(const Row& row);
    void add(const Rows& rows) {
        for (const Row& row : rows) add(row);
    }
    std::vector<CombinationCount> counts() const;
    /// P(event) per landing with its interval (event_probability's, without the
    /// importance-weighted estimate, which needs every row).
    ProbabilityEstimate estimate(double confidence) const;

private:
    /// The interval from the complete replicates of an lhs or sobol design.
    ProbabilityEstimate replicate_estimate(ProbabilityEstimate e) const;

    const Campaign& campaign_;
    RowPredicate event_;
    CombinationScope scope_;
    long events_ = 0, trials_ = 0;
    std::vector<long> replicate_events_, replicate_trials_;  ///< replicated designs: by replicate
    std::vector<long> stratum_index_;                      ///< stratified: stratum → counts_ index, −1 out of scope
    std::vector<CombinationCount> counts_;                 ///< stratified: by stratum
    std::map<std::uint64_t, CombinationCount> by_mask_;    ///< the other modes
};

/// The combinations in scope with their counts of `event` in `rows` (EventTally).
std::vector<CombinationCount> combination_counts(const Campaign& campaign, const std::vector<Stratum>& strata,
                                                 const Rows& rows, const RowPredicate& event,
                                                 const CombinationScope& scope);

/// The mass of the combinations in scope that `counts` leaves out: the residual of
/// the strata not enumerated (stratified), or those never sampled (other modes).
double unsampled_mass(const Campaign& campaign, const std::vector<CombinationCount>& counts,
                      const CombinationScope& scope);

/// The stratified estimate over `counts` (stratified_estimate with unsampled_mass).
StratifiedEstimate combination_estimate(const Campaign& campaign, const std::vector<CombinationCount>& counts,
                                        const CombinationScope& scope, double confidence);

/// P(event) per landing with its interval, the event counted only in rows of
/// combinations in `scope`.
ProbabilityEstimate event_probability(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                      double confidence, const RowPredicate& event, const CombinationScope& scope);

}  // namespace isbs
