#pragma once
// Probability estimates and their confidence intervals for campaign reports
// (docs/statistics.md). Every interval is valid: it covers the truth with probability
// ≥ the stated confidence, also when no event was seen.
//
// Conventions of the whole module (quantiles.h too):
// - Bad arguments throw std::invalid_argument: negative counts, events > trials,
//   confidence outside (0, 1), spans of different lengths, negative or non-finite
//   weights or likelihood ratios.
// - A point statistic the data cannot define is NaN (the mean of no values, the
//   standard deviation of one), never a made-up number.
// - An interval the data cannot narrow is the widest valid one: [0, 1] for a
//   probability, (−∞, +∞) for a mean or a location.
// - Sums run in index order: the same inputs give the same bits.

#include <cstdint>
#include <span>
#include <vector>

namespace isbs {

struct Interval {
    double low;
    double high;
};

/// Exact (Clopper–Pearson) interval for a binomial probability from k events in n
/// trials, α = 1 − confidence:
///   low  = Beta⁻¹(α/2; k, n−k+1),    0 when k = 0,
///   high = Beta⁻¹(1−α/2; k+1, n−k),  1 when k = n;
/// n = 0 gives [0, 1]. Each tail misses with probability ≤ α/2 for every p.
Interval clopper_pearson(long events, long trials, double confidence);

/// One stratum s (fault combination): its exact weight w_s = P(that combination),
/// and k_s events in n_s runs sampled inside it.
struct StratumCount {
    double weight;
    long events;
    long trials;
};

struct StratifiedEstimate {
    double estimate;       ///< Σ w_s k_s / n_s over the sampled strata
    double low;            ///< Σ w_s L_s
    double high;           ///< min(1, Σ w_s U_s + residual_mass)
    double residual_mass;  ///< the mass the estimate leaves out (see below)
    /// Per input stratum, its Clopper–Pearson bounds at level α/m; [0, 0] for one of
    /// weight 0 or without runs (whose weight is in residual_mass), so that
    /// high = min(1, Σ w_s bounds_s.high + residual_mass).
    std::vector<Interval> stratum_bounds;
};

/// Stratified estimate with a Bonferroni interval (docs/statistics.md, "Stratified (Bonferroni)").
/// A stratum *counts* when w_s > 0 and n_s > 0; with m counting strata, each gets
/// its Clopper–Pearson bounds [L_s, U_s] at level α/m. By the union bound all m
/// cover their rates at once with probability ≥ 1 − α, and then low ≤ P ≤ high
/// whatever the event rate inside the residual mass r is.
/// - A stratum with w_s = 0 contributes nothing whatever its bounds, so it spends
///   no share of α (it does not count in m): this keeps validity and is tighter.
/// - A stratum with w_s > 0 but n_s = 0 has no data: its weight joins r (it adds
///   0 to the estimate and to `low`, w_s to `high`) and it does not count in m.
///   The returned residual_mass is r plus those weights.
/// Requires every w_s and r in [0, 1].
StratifiedEstimate stratified_estimate(std::span<const StratumCount> strata, double residual_mass,
                                       double confidence);

struct WeightedEstimate {
    double estimate;               ///< Σ_j L_j 1[event_j] / n
    double effective_sample_size;  ///< (Σ_j L_j)² / Σ_j L_j²; NaN when every L_j = 0 (or n = 0)
    double standard_error;         ///< sd(L·1[event]) / √n with the (n − 1) sd; NaN when n < 2
};

/// The classic importance-sampling estimate from per-run likelihood ratios
/// L_j = p(F_j)/q(F_j) ≥ 0 and event flags (nonzero = event), to report beside the
/// stratified interval; n = 0 gives a NaN estimate.
WeightedEstimate weighted_estimate(std::span<const double> likelihood_ratios, std::span<const std::uint8_t> events);

/// McNemar's exact test of "A and B fail equally often" on paired runs, from the
/// discordant counts b = only A has the event, c = only B has it: two-sided
///   p = min(1, 2 P(X ≤ min(b, c))),  X ~ Bin(b + c, 1/2);   1 when b + c = 0.
double mcnemar_exact_p(long only_a, long only_b);

struct MeanInterval {
    double mean;
    double low;
    double high;
    long n;
};

/// Student-t interval for the mean of independent values x_i:
///   mean ± t_{1−α/2, n−1} · s / √n,   s the (n − 1) standard deviation.
/// Exact for normal values, asymptotically valid otherwise. With n = 1 the spread is
/// unknown: the interval is (−∞, +∞) around the one value; with n = 0 the mean is NaN too.
MeanInterval mean_interval(std::span<const double> values, double confidence);

/// mean_interval of the paired differences d_i = a_i − b_i.
MeanInterval paired_mean_difference(std::span<const double> a, std::span<const double> b, double confidence);

}  // namespace isbs
