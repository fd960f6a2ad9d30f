#pragma once
// Percentiles, their distribution-free intervals, and means/standard deviations of
// per-run values (docs/statistics.md, "Distributions, quantiles and censoring"). Conventions as in
// intervals.h: bad arguments throw std::invalid_argument (also unsorted input or
// a NaN where sorted values are required), undefined statistics are NaN, bounds the
// data cannot give are ±∞, sums run in index order.

#include <span>

#include "intervals.h"

namespace isbs {

/// The inverse empirical CDF, an order statistic of the n sorted values:
///   x_(r), r = max(1, ⌈n q⌉)   (1-based; q = 0 → the minimum, q = 1 → the maximum).
/// A decimal q such as 0.07 is not exact in binary: n q within a relative 8ε
/// (ε = 2⁻⁵², so ≈ 2e-15) of an integer counts as that integer (q = 0.07,
/// n = 100 → x_(7), not x_(8)). NaN when n = 0.
double exact_quantile(std::span<const double> sorted, double q);

/// The smallest value whose cumulative weight reaches q of the total W:
///   x_(r), r = min{ i : S_i ≥ q W and S_i > 0 },  S_i = w_1 + … + w_i in index order,
/// with the same relative 8ε allowance on S_i ≥ q W. Equal weights give exact_quantile;
/// q = 0 gives the smallest value of positive weight. Weights finite, ≥ 0, W > 0.
double weighted_quantile(std::span<const double> sorted_values, std::span<const double> weights_in_same_order,
                         double q);

/// Distribution-free confidence interval for the q-quantile ξ_q from n sorted
/// values, α = 1 − confidence, F the CDF of B ~ Bin(n, q):
///   low  = x_(l),  l = min{ j : F(j) ≥ α/2 },        −∞ when l = 0;
///   high = x_(u),  u = 1 + min{ j : P(B > j) ≤ α/2 }, +∞ when u = n + 1.
/// x_(l) > ξ_q needs fewer than l values ≤ ξ_q, probability F(l − 1) < α/2;
/// x_(u) < ξ_q needs at least u values < ξ_q, probability ≤ P(B ≥ u) ≤ α/2: the
/// coverage is ≥ confidence for any distribution (ties only add to it). The bounds
/// are never clamped to the sample's range, which would break that guarantee when
/// n is too small for the tail (e.g. n = 20, q = 0.99: P(x_(n) ≥ ξ_q) ≈ 0.18).
/// n = 0 gives (−∞, +∞).
Interval quantile_interval(std::span<const double> sorted, double q, double confidence);

struct Moments {
    long n;     ///< values (weighted: values of positive weight)
    double mean;
    double sd;  ///< sample standard deviation; NaN when n < 2
};

/// Two passes in index order: mean = Σ x_i / n, then sd² = Σ (x_i − mean)² / (n − 1)
/// (no cancellation from a large common offset). n = 0 gives a NaN mean.
Moments moments_in_order(std::span<const double> values);

/// Weighted (reliability weights, e.g. likelihood ratios) in two passes in index
/// order, W = Σ w_i, V = Σ w_i²:
///   mean = Σ w_i x_i / W,   sd² = Σ w_i (x_i − mean)² / (W − V / W),
/// which is moments_in_order when the weights are equal (any scale). Weights finite
/// and ≥ 0; a value of weight 0 is ignored. Mean NaN when W = 0, sd NaN with fewer
/// than two positive weights.
Moments weighted_moments(std::span<const double> values, std::span<const double> weights);

}  // namespace isbs
