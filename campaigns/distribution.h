#pragma once
// The distribution of one random campaign input, sampled by inverse CDF from a
// uniform u in (0, 1) (see random_stream.h), so a sample is a pure function of u.
// One small struct per kind, each with its own check, quantile, text and mean, and
// `Distribution` the variant of them (as Drake's common/schema/stochastic.h).

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace isbs {

using DistributionProblem = std::optional<std::string>;

/// X = value.
struct FixedDistribution {
    double value = 0.0;
    DistributionProblem problem() const;  ///< value not finite
    double quantile(double u) const;      ///< value
    std::string describe() const;         ///< "fixed(5600)"
    double expected_value() const;        ///< value
};

/// X = min + u (max − min), min < max.
struct UniformDistribution {
    double min = 0.0;
    double max = 0.0;
    DistributionProblem problem() const;  ///< a bound not finite, or min >= max
    double quantile(double u) const;      ///< clamped to [min, max] to absorb rounding
    std::string describe() const;         ///< "uniform(min 4800, max 6400)"
    double expected_value() const;        ///< (min + max)/2
};

/// X = exp(log min + u (log max − log min)), 0 < min < max.
struct LogUniformDistribution {
    double min = 0.0;
    double max = 0.0;
    DistributionProblem problem() const;  ///< a bound not finite, min <= 0, or min >= max
    double quantile(double u) const;      ///< clamped to [min, max] to absorb rounding
    std::string describe() const;         ///< "loguniform(min 1e-06, max 0.001)"
    double expected_value() const;        ///< (max − min)/(log max − log min)
};

/// The support [lower, upper] a normal or lognormal is truncated to, on X itself; an
/// absent bound leaves that side unbounded.
struct Truncation {
    std::optional<double> lower{};
    std::optional<double> upper{};
};

/// X ~ N(mean, sd²), sd > 0, truncated to `truncation`.
/// Quantile: X = mean + sd · z with z = Φ⁻¹(Φ(a) + u (Φ(b) − Φ(a))) for the standardised
/// bounds a = (lower − mean)/sd, b = (upper − mean)/sd (∓∞ when absent), untruncated being
/// z = Φ⁻¹(u). When a >= 0 the interval lies in the upper tail and the same point is
/// computed from the complements Q = 1 − Φ, z = Q⁻¹(Q(a) − u (Q(a) − Q(b))), which keeps
/// full relative precision far out (e.g. [6 sd, 7 sd]). Clamped to the truncation.
struct NormalDistribution {
    double mean = 0.0;
    double sd = 0.0;
    Truncation truncation{};
    /// Not finite, sd <= 0, lower >= upper, or no probability mass in double precision
    /// (less than the smallest normal double, about 2.2e-308).
    DistributionProblem problem() const;
    double quantile(double u) const;
    std::string describe() const;  ///< "normal(mean 5600, sd 280) on [4800, 6400]"
    /// E X = mean + sd (φ(a) − φ(b))/(Φ(b) − Φ(a)).
    double expected_value() const;
};

/// log X ~ N(mu, sigma²), sigma > 0: mu and sigma are the mean and standard deviation of
/// log X, not of X. The truncation is on X itself (a lower bound <= 0 cuts nothing).
/// Quantile: X = exp(mu + sigma · z), z as for the normal with the standardised bounds
/// a = (log lower − mu)/sigma, b = (log upper − mu)/sigma; clamped to the truncation.
struct LogNormalDistribution {
    double mu = 0.0;
    double sigma = 0.0;
    Truncation truncation{};
    /// As the normal's: not finite, sigma <= 0, lower >= upper, or no probability mass.
    DistributionProblem problem() const;
    double quantile(double u) const;
    std::string describe() const;  ///< "lognormal(mu 0, sigma 0.25) on [0.5, inf)"
    /// E X = exp(mu + sigma²/2) (Φ(b − sigma) − Φ(a − sigma))/(Φ(b) − Φ(a)).
    double expected_value() const;
};

/// Category i, in the order given, with probability weights[i].
struct CategoricalDistribution {
    std::vector<std::string> names{};
    std::vector<double> weights{};
    /// Names and weights empty, unequal in number, duplicated, negative, not finite or
    /// not summing to 1 within 1e-9.
    DistributionProblem problem() const;
    /// The category index i whose cumulative weight interval [w_0 + … + w_(i−1),
    /// w_0 + … + w_i) contains u · Σw (scaling by the total keeps the frequencies exactly
    /// the weights' shares); a category of weight 0 is never chosen.
    std::size_t category(double u) const;
    double quantile(double u) const;       ///< NaN: categories are drawn with `category`
    std::string describe() const;          ///< "categorical(dry 0.8, wet 0.2)"
    double expected_value() const;         ///< NaN (not applicable)
};

/// One distribution of any kind; a default one is fixed at 0.
using Distribution = std::variant<FixedDistribution, UniformDistribution, LogUniformDistribution,
                                  NormalDistribution, LogNormalDistribution, CategoricalDistribution>;

/// Why `distribution` cannot be sampled, in domain words, or nullopt when it can.
DistributionProblem distribution_problem(const Distribution& distribution);

/// The u-quantile, u in (0, 1), of a distribution that has no problem; never throws.
double sample(const Distribution& distribution, double u);

/// Short text for reports; numbers are written in their shortest round-trip form.
std::string describe(const Distribution& distribution);

/// The exact mean of a distribution that has no problem.
double distribution_mean(const Distribution& distribution);

}  // namespace isbs
