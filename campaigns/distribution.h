#pragma once
// The distribution of one random campaign input, sampled by inverse CDF from a
// uniform u in (0, 1) (see random_stream.h), so a sample is a pure function of u.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace isbs {

enum class DistributionKind { fixed, uniform, loguniform, normal, lognormal, categorical };

/// One distribution; only the fields of its `kind` are read:
///   fixed        value                      X = value
///   uniform      min < max                  X = min + u (max − min)
///   loguniform   0 < min < max              X = exp(log min + u (log max − log min))
///   normal       mean, sd > 0               X ~ N(mean, sd²), truncated to [lower, upper] when given
///   lognormal    mu, sigma > 0              log X ~ N(mu, sigma²): mu and sigma are the mean and
///                                           standard deviation of log X, not of X; the truncation
///                                           [lower, upper] is on X itself (a lower bound <= 0 cuts nothing)
///   categorical  names, weights             category i with probability weights[i], in the order given
/// Either truncation bound may be absent; the other side is then unbounded. Every field
/// has a default, so designated initialisers name only the fields of their kind.
struct Distribution {
    DistributionKind kind = DistributionKind::fixed;
    double value = 0.0;
    double min = 0.0;
    double max = 0.0;
    double mean = 0.0;
    double sd = 0.0;
    double mu = 0.0;
    double sigma = 0.0;
    std::optional<double> lower{};
    std::optional<double> upper{};
    std::vector<std::string> names{};
    std::vector<double> weights{};
};

/// Why `distribution` cannot be sampled, in domain words, or nullopt when it can:
/// a non-finite number, sd or sigma <= 0, min >= max, loguniform min <= 0,
/// truncation with lower >= upper or with no probability mass in double precision
/// (less than the smallest normal double, about 2.2e-308), or categorical names and
/// weights that are empty, unequal in number, duplicated, negative or not summing
/// to 1 within 1e-9.
std::optional<std::string> distribution_problem(const Distribution& distribution);

/// The u-quantile, u in (0, 1), of a distribution that has no problem; never throws.
/// Normal: X = mean + sd · z with z = Φ⁻¹(Φ(a) + u (Φ(b) − Φ(a))) for the standardised
/// bounds a, b (∓∞ when absent), untruncated being a = −∞, b = +∞, so z = Φ⁻¹(u). When
/// a >= 0 the interval lies in the upper tail and the same point is computed from the
/// complements Q = 1 − Φ, z = Q⁻¹(Q(a) − u (Q(a) − Q(b))), which keeps full relative
/// precision far out (e.g. [6 sd, 7 sd]). Lognormal: X = exp(mu + sigma · z), the same
/// z for the bounds a = (log lower − mu)/sigma, b = (log upper − mu)/sigma. The result
/// is clamped to the support to absorb rounding. Categorical: NaN (use sample_category).
double sample(const Distribution& distribution, double u);

/// The category index i, in the order given, whose cumulative weight interval
/// [w_0 + … + w_(i−1), w_0 + … + w_i) contains u · Σw (scaling by the total keeps
/// the frequencies exactly the weights' shares); a category of weight 0 is never
/// chosen. 0 for a distribution that is not categorical.
std::size_t sample_category(const Distribution& distribution, double u);

/// Short text for reports, e.g. "normal(mean 5600, sd 280) on [4800, 6400]",
/// "lognormal(mu 0, sigma 0.25) on [0.5, inf)", "categorical(dry 0.8, wet 0.2)".
/// Numbers are written in their shortest round-trip form.
std::string describe(const Distribution& distribution);

/// The exact mean of a distribution that has no problem:
///   uniform (min + max)/2; loguniform (max − min)/(log max − log min);
///   normal mean + sd (φ(a) − φ(b))/(Φ(b) − Φ(a)) for the standardised bounds a, b;
///   lognormal exp(mu + sigma²/2) (Φ(b − sigma) − Φ(a − sigma))/(Φ(b) − Φ(a));
///   categorical NaN (not applicable).
double distribution_mean(const Distribution& distribution);

}  // namespace isbs
