#pragma once
// The per-run values the campaign statistics need, read once from the checkpoint in
// index order, and the one estimator of P(event ∧ selection) that every probability
// in the reports goes through (STATISTICS.md): Clopper–Pearson in plain Monte
// Carlo; the Bonferroni-combined stratified bound over strata (stratified mode) or
// over fault combinations (importance sampling), plus the residual mass.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "campaign.h"
#include "checkpoint.h"
#include "landing_result.h"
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
    double stop_distance_m;
    double brake_pressure_median_pa;  ///< NaN when anti-skid never ran
    bool overrun;
    std::uint64_t fault_mask;         ///< bit i: campaign fault i present
    LandingStatus status;
};

using Rows = std::vector<Row>;
using RowPredicate = std::function<bool(const Row&)>;

/// The rows of every configuration, in index order.
std::vector<Rows> read_rows(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done);

/// Statistical weight of each row: w_s / n_s (stratified), L / n (importance), 1 / n.
std::vector<double> row_weights(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                long runs_done);

/// P(event ∧ select) per landing with its interval; `add_residual` adds the mass of
/// the fault combinations never sampled to the upper bound (whenever `select` admits faults).
ProbabilityEstimate event_probability(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                                      double confidence, double residual, const RowPredicate& event,
                                      const RowPredicate& select, bool add_residual);

}  // namespace isbs
