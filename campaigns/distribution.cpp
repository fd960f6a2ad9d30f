#include "distribution.h"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numeric>
#include <set>
#include <string_view>
#include <utility>
#include <variant>

#include "atomic_file.h"
#include "text.h"

namespace isbs {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double categorical_sum_tolerance = 1e-9;

/// The probabilities handed to a quantile are kept in [smallest double, 1 − 2^-53],
/// strictly inside (0, 1), so the quantile is finite whatever the rounding before it.
constexpr double smallest_probability = std::numeric_limits<double>::denorm_min();
constexpr double largest_probability = 1.0 - 0x1p-53;

/// N(0, 1), built on first use so it is ready even for other files' static initialisers.
const boost::math::normal& standard_normal() {
    static const boost::math::normal distribution;
    return distribution;
}

/// A truncation interval [a, b] in standard-normal units, with the probabilities of its
/// ends taken on the side where they are accurate: Φ(a), Φ(b) when a < 0, otherwise the
/// upper-tail complements Q(a), Q(b), Q = 1 − Φ, which keep full relative precision there.
struct StandardInterval {
    double a;
    double b;
    bool upper_tail;
    double at_a;  ///< Φ(a), or Q(a) in the upper tail
    double at_b;  ///< Φ(b), or Q(b) in the upper tail
};

StandardInterval standard_interval(double a, double b) {
    if (a < 0.0) {
        return {a, b, false, boost::math::cdf(standard_normal(), a), boost::math::cdf(standard_normal(), b)};
    }
    return {a, b, true, boost::math::cdf(boost::math::complement(standard_normal(), a)),
            boost::math::cdf(boost::math::complement(standard_normal(), b))};
}

/// The interval of a truncation in standard-normal units: a = standardise(lower),
/// b = standardise(upper), an absent bound being ∓∞.
template <class Standardise>
StandardInterval standard_interval(const Truncation& truncation, Standardise standardise) {
    return standard_interval(truncation.lower ? standardise(*truncation.lower) : -infinity,
                             truncation.upper ? standardise(*truncation.upper) : infinity);
}

/// a = (lower − mean)/sd, b = (upper − mean)/sd.
StandardInterval standard_interval(const NormalDistribution& d) {
    return standard_interval(d.truncation, [&d](double x) { return (x - d.mean) / d.sd; });
}

/// a = (log lower − mu)/sigma, b = (log upper − mu)/sigma; a bound <= 0 is −∞.
StandardInterval standard_interval(const LogNormalDistribution& d) {
    return standard_interval(d.truncation,
                             [&d](double x) { return x > 0.0 ? (std::log(x) - d.mu) / d.sigma : -infinity; });
}

/// P(a < Z < b) = Φ(b) − Φ(a) = Q(a) − Q(b).
double probability_mass(const StandardInterval& interval) {
    return interval.upper_tail ? interval.at_a - interval.at_b : interval.at_b - interval.at_a;
}

/// The u-quantile of Z restricted to [a, b]: Φ⁻¹(Φ(a) + u (Φ(b) − Φ(a))), or in the upper
/// tail Q⁻¹(Q(a) + u (Q(b) − Q(a))).
double truncated_standard_quantile(const StandardInterval& interval, double u) {
    const double p = std::clamp(interval.at_a + u * (interval.at_b - interval.at_a), smallest_probability,
                                largest_probability);
    if (interval.upper_tail) return boost::math::quantile(boost::math::complement(standard_normal(), p));
    return boost::math::quantile(standard_normal(), p);
}

double clamp_to_truncation(const Truncation& truncation, double x) {
    return std::clamp(x, truncation.lower.value_or(-infinity), truncation.upper.value_or(infinity));
}

/// `x` to 12 significant digits, so a sum such as 0.9700000000000001 reads "0.97".
std::string rounded_text(double x) { return significant_text(x, 12); }

std::string truncation_text(const Truncation& truncation) {
    return (truncation.lower ? "[" + shortest_text(*truncation.lower) : std::string("(-inf")) + ", " +
           (truncation.upper ? shortest_text(*truncation.upper) + "]" : std::string("inf)"));
}

/// " on [lower, upper]" when truncated, otherwise empty.
std::string truncation_suffix(const Truncation& truncation) {
    return truncation.lower || truncation.upper ? " on " + truncation_text(truncation) : "";
}

DistributionProblem first_non_finite(std::initializer_list<std::pair<std::string_view, double>> named_numbers) {
    for (const auto& [name, x] : named_numbers) {
        if (!std::isfinite(x)) return std::string(name) + " must be a finite number (it is " + shortest_text(x) + ")";
    }
    return std::nullopt;
}

/// Finite bounds with min < max, and min > 0 on a log scale.
DistributionProblem range_problem(double min, double max, bool log_scale) {
    if (auto problem = first_non_finite({{"min", min}, {"max", max}})) return problem;
    if (log_scale && !(min > 0.0)) return "loguniform min must be positive (it is " + shortest_text(min) + ")";
    if (!(min < max)) return "min must be below max (min " + shortest_text(min) + ", max " + shortest_text(max) + ")";
    return std::nullopt;
}

/// Finite bounds with lower < upper that leave probability mass.
template <class LocationScale>
DistributionProblem truncation_problem(const LocationScale& d) {
    const Truncation& t = d.truncation;
    for (const auto& [name, bound] : {std::pair{"lower", t.lower}, std::pair{"upper", t.upper}}) {
        if (bound && !std::isfinite(*bound)) {
            return std::string("truncation ") + name + " bound must be a finite number (it is " +
                   shortest_text(*bound) + ")";
        }
    }
    if (t.lower && t.upper && !(*t.lower < *t.upper)) {
        return "truncation lower bound must be below upper bound (lower " + shortest_text(*t.lower) + ", upper " +
               shortest_text(*t.upper) + ")";
    }
    if (!(probability_mass(standard_interval(d)) >= std::numeric_limits<double>::min())) {
        return "truncation to " + truncation_text(t) + " leaves no probability mass";
    }
    return std::nullopt;
}

/// A finite location and a finite positive scale, then the truncation's problem.
template <class LocationScale>
DistributionProblem location_scale_problem(const LocationScale& d, std::string_view location_name, double location,
                                           std::string_view scale_name, double scale) {
    if (auto problem = first_non_finite({{location_name, location}, {scale_name, scale}})) return problem;
    if (!(scale > 0.0)) return "standard deviation must be positive (it is " + shortest_text(scale) + ")";
    return truncation_problem(d);
}

}  // namespace

DistributionProblem FixedDistribution::problem() const { return first_non_finite({{"value", value}}); }
double FixedDistribution::quantile(double /*u*/) const { return value; }
std::string FixedDistribution::describe() const { return "fixed(" + shortest_text(value) + ")"; }
double FixedDistribution::expected_value() const { return value; }

DistributionProblem UniformDistribution::problem() const { return range_problem(min, max, false); }
double UniformDistribution::quantile(double u) const { return std::clamp(min + u * (max - min), min, max); }
std::string UniformDistribution::describe() const {
    return "uniform(min " + shortest_text(min) + ", max " + shortest_text(max) + ")";
}
double UniformDistribution::expected_value() const { return 0.5 * (min + max); }

DistributionProblem LogUniformDistribution::problem() const { return range_problem(min, max, true); }
double LogUniformDistribution::quantile(double u) const {
    const double log_min = std::log(min);
    return std::clamp(std::exp(log_min + u * (std::log(max) - log_min)), min, max);
}
std::string LogUniformDistribution::describe() const {
    return "loguniform(min " + shortest_text(min) + ", max " + shortest_text(max) + ")";
}
double LogUniformDistribution::expected_value() const { return (max - min) / (std::log(max) - std::log(min)); }

DistributionProblem NormalDistribution::problem() const {
    return location_scale_problem(*this, "mean", mean, "standard deviation", sd);
}
double NormalDistribution::quantile(double u) const {
    return clamp_to_truncation(truncation, mean + sd * truncated_standard_quantile(standard_interval(*this), u));
}
std::string NormalDistribution::describe() const {
    return "normal(mean " + shortest_text(mean) + ", sd " + shortest_text(sd) + ")" + truncation_suffix(truncation);
}
double NormalDistribution::expected_value() const {
    const StandardInterval interval = standard_interval(*this);
    const double density_difference =
        boost::math::pdf(standard_normal(), interval.a) - boost::math::pdf(standard_normal(), interval.b);
    return mean + sd * density_difference / probability_mass(interval);
}

DistributionProblem LogNormalDistribution::problem() const {
    return location_scale_problem(*this, "mu", mu, "sigma", sigma);
}
double LogNormalDistribution::quantile(double u) const {
    return clamp_to_truncation(truncation, std::exp(mu + sigma * truncated_standard_quantile(standard_interval(*this), u)));
}
std::string LogNormalDistribution::describe() const {
    return "lognormal(mu " + shortest_text(mu) + ", sigma " + shortest_text(sigma) + ")" +
           truncation_suffix(truncation);
}
double LogNormalDistribution::expected_value() const {
    const StandardInterval interval = standard_interval(*this);
    const StandardInterval shifted = standard_interval(interval.a - sigma, interval.b - sigma);
    // Combined in logs, so a huge exp(mu + sigma²/2) and a tiny mass ratio do not make inf · 0.
    return std::exp(mu + 0.5 * sigma * sigma + std::log(probability_mass(shifted)) -
                    std::log(probability_mass(interval)));
}

DistributionProblem CategoricalDistribution::problem() const {
    if (names.empty()) return "categorical needs at least one category";
    if (names.size() != weights.size()) {
        return "categorical needs one weight per category (" + std::to_string(names.size()) + " categories, " +
               std::to_string(weights.size()) + " weights)";
    }
    std::set<std::string_view> seen;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string& name = names[i];
        if (!seen.insert(name).second) return "category " + name + " is listed twice";
        const std::string weight_name = "weight of " + name;
        if (auto problem = first_non_finite({{weight_name, weights[i]}})) return problem;
        if (weights[i] < 0.0) return weight_name + " must not be negative (it is " + shortest_text(weights[i]) + ")";
    }
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    if (!(std::fabs(total - 1.0) <= categorical_sum_tolerance)) {
        return "categorical weights must sum to 1 (they sum to " + rounded_text(total) + ")";
    }
    return std::nullopt;
}

std::size_t CategoricalDistribution::category(double u) const {
    const double target = u * std::accumulate(weights.begin(), weights.end(), 0.0);
    double cumulative = 0.0;
    std::size_t last_possible = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0)) continue;
        cumulative += weights[i];
        if (target < cumulative) return i;
        last_possible = i;
    }
    return last_possible;
}

double CategoricalDistribution::quantile(double /*u*/) const { return not_a_number; }

std::string CategoricalDistribution::describe() const {
    std::string text = "categorical(";
    for (std::size_t i = 0; i < names.size() && i < weights.size(); ++i) {
        text += (i == 0 ? "" : ", ") + names[i] + " " + shortest_text(weights[i]);
    }
    return text + ")";
}

double CategoricalDistribution::expected_value() const { return not_a_number; }

DistributionProblem distribution_problem(const Distribution& distribution) {
    return std::visit([](const auto& d) { return d.problem(); }, distribution);
}

double sample(const Distribution& distribution, double u) {
    return std::visit([u](const auto& d) { return d.quantile(u); }, distribution);
}

std::string describe(const Distribution& distribution) {
    return std::visit([](const auto& d) { return d.describe(); }, distribution);
}

double distribution_mean(const Distribution& distribution) {
    return std::visit([](const auto& d) { return d.expected_value(); }, distribution);
}

}  // namespace isbs
