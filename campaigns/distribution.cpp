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

#include "atomic_file.h"
#include "text.h"

namespace isbs {
namespace {

using Problem = std::optional<std::string>;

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

/// The interval of a normal's or lognormal's truncation: a = (lower − mean)/sd or
/// (log lower − mu)/sigma, likewise b; an absent bound is ∓∞, as is a lognormal bound <= 0.
StandardInterval standard_interval(const Distribution& d) {
    const auto standardise = [&d](double x) {
        if (d.kind == DistributionKind::normal) return (x - d.mean) / d.sd;
        return x > 0.0 ? (std::log(x) - d.mu) / d.sigma : -infinity;
    };
    return standard_interval(d.lower ? standardise(*d.lower) : -infinity,
                             d.upper ? standardise(*d.upper) : infinity);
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

double clamp_to_truncation(const Distribution& d, double x) {
    return std::clamp(x, d.lower.value_or(-infinity), d.upper.value_or(infinity));
}

/// `x` to 12 significant digits, so a sum such as 0.9700000000000001 reads "0.97".
std::string rounded_text(double x) { return significant_text(x, 12); }

std::string truncation_text(const Distribution& d) {
    return (d.lower ? "[" + shortest_text(*d.lower) : std::string("(-inf")) + ", " +
           (d.upper ? shortest_text(*d.upper) + "]" : std::string("inf)"));
}

Problem first_non_finite(std::initializer_list<std::pair<std::string_view, double>> named_numbers) {
    for (const auto& [name, x] : named_numbers) {
        if (!std::isfinite(x)) return std::string(name) + " must be a finite number (it is " + shortest_text(x) + ")";
    }
    return std::nullopt;
}

Problem range_problem(const Distribution& d) {
    if (auto problem = first_non_finite({{"min", d.min}, {"max", d.max}})) return problem;
    if (d.kind == DistributionKind::loguniform && !(d.min > 0.0)) {
        return "loguniform min must be positive (it is " + shortest_text(d.min) + ")";
    }
    if (!(d.min < d.max)) return "min must be below max (min " + shortest_text(d.min) + ", max " + shortest_text(d.max) + ")";
    return std::nullopt;
}

Problem truncation_problem(const Distribution& d) {
    for (const auto& [name, bound] : {std::pair{"lower", d.lower}, std::pair{"upper", d.upper}}) {
        if (bound && !std::isfinite(*bound)) {
            return std::string("truncation ") + name + " bound must be a finite number (it is " +
                   shortest_text(*bound) + ")";
        }
    }
    if (d.lower && d.upper && !(*d.lower < *d.upper)) {
        return "truncation lower bound must be below upper bound (lower " + shortest_text(*d.lower) + ", upper " +
               shortest_text(*d.upper) + ")";
    }
    if (!(probability_mass(standard_interval(d)) >= std::numeric_limits<double>::min())) {
        return "truncation to " + truncation_text(d) + " leaves no probability mass";
    }
    return std::nullopt;
}

Problem normal_problem(const Distribution& d) {
    const bool is_normal = d.kind == DistributionKind::normal;
    const double location = is_normal ? d.mean : d.mu;
    const double scale = is_normal ? d.sd : d.sigma;
    if (auto problem = first_non_finite({{is_normal ? "mean" : "mu", location},
                                         {is_normal ? "standard deviation" : "sigma", scale}})) {
        return problem;
    }
    if (!(scale > 0.0)) return "standard deviation must be positive (it is " + shortest_text(scale) + ")";
    return truncation_problem(d);
}

Problem categorical_problem(const Distribution& d) {
    if (d.names.empty()) return "categorical needs at least one category";
    if (d.names.size() != d.weights.size()) {
        return "categorical needs one weight per category (" + std::to_string(d.names.size()) + " categories, " +
               std::to_string(d.weights.size()) + " weights)";
    }
    std::set<std::string_view> seen;
    for (std::size_t i = 0; i < d.names.size(); ++i) {
        const std::string& name = d.names[i];
        if (!seen.insert(name).second) return "category " + name + " is listed twice";
        const std::string weight_name = "weight of " + name;
        if (auto problem = first_non_finite({{weight_name, d.weights[i]}})) return problem;
        if (d.weights[i] < 0.0) return weight_name + " must not be negative (it is " + shortest_text(d.weights[i]) + ")";
    }
    const double total = std::accumulate(d.weights.begin(), d.weights.end(), 0.0);
    if (!(std::fabs(total - 1.0) <= categorical_sum_tolerance)) {
        return "categorical weights must sum to 1 (they sum to " + rounded_text(total) + ")";
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::string> distribution_problem(const Distribution& distribution) {
    switch (distribution.kind) {
        case DistributionKind::fixed:
            return first_non_finite({{"value", distribution.value}});
        case DistributionKind::uniform:
        case DistributionKind::loguniform:
            return range_problem(distribution);
        case DistributionKind::normal:
        case DistributionKind::lognormal:
            return normal_problem(distribution);
        case DistributionKind::categorical:
            break;
    }
    return categorical_problem(distribution);
}

double sample(const Distribution& distribution, double u) {
    const Distribution& d = distribution;
    switch (d.kind) {
        case DistributionKind::fixed:
            return d.value;
        case DistributionKind::uniform:
            return std::clamp(d.min + u * (d.max - d.min), d.min, d.max);
        case DistributionKind::loguniform: {
            const double log_min = std::log(d.min);
            return std::clamp(std::exp(log_min + u * (std::log(d.max) - log_min)), d.min, d.max);
        }
        case DistributionKind::normal:
            return clamp_to_truncation(d, d.mean + d.sd * truncated_standard_quantile(standard_interval(d), u));
        case DistributionKind::lognormal:
            return clamp_to_truncation(d, std::exp(d.mu + d.sigma * truncated_standard_quantile(standard_interval(d), u)));
        case DistributionKind::categorical:
            break;
    }
    return not_a_number;
}

std::size_t sample_category(const Distribution& distribution, double u) {
    if (distribution.kind != DistributionKind::categorical) return 0;
    const std::vector<double>& weights = distribution.weights;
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

std::string describe(const Distribution& distribution) {
    const Distribution& d = distribution;
    const std::string truncation = d.lower || d.upper ? " on " + truncation_text(d) : "";
    switch (d.kind) {
        case DistributionKind::fixed:
            return "fixed(" + shortest_text(d.value) + ")";
        case DistributionKind::uniform:
            return "uniform(min " + shortest_text(d.min) + ", max " + shortest_text(d.max) + ")";
        case DistributionKind::loguniform:
            return "loguniform(min " + shortest_text(d.min) + ", max " + shortest_text(d.max) + ")";
        case DistributionKind::normal:
            return "normal(mean " + shortest_text(d.mean) + ", sd " + shortest_text(d.sd) + ")" + truncation;
        case DistributionKind::lognormal:
            return "lognormal(mu " + shortest_text(d.mu) + ", sigma " + shortest_text(d.sigma) + ")" + truncation;
        case DistributionKind::categorical:
            break;
    }
    std::string text = "categorical(";
    for (std::size_t i = 0; i < d.names.size() && i < d.weights.size(); ++i) {
        text += (i == 0 ? "" : ", ") + d.names[i] + " " + shortest_text(d.weights[i]);
    }
    return text + ")";
}

double distribution_mean(const Distribution& distribution) {
    const Distribution& d = distribution;
    switch (d.kind) {
        case DistributionKind::fixed:
            return d.value;
        case DistributionKind::uniform:
            return 0.5 * (d.min + d.max);
        case DistributionKind::loguniform:
            return (d.max - d.min) / (std::log(d.max) - std::log(d.min));
        case DistributionKind::normal: {
            const StandardInterval interval = standard_interval(d);
            const double density_difference =
                boost::math::pdf(standard_normal(), interval.a) - boost::math::pdf(standard_normal(), interval.b);
            return d.mean + d.sd * density_difference / probability_mass(interval);
        }
        case DistributionKind::lognormal: {
            const StandardInterval interval = standard_interval(d);
            const StandardInterval shifted = standard_interval(interval.a - d.sigma, interval.b - d.sigma);
            // Combined in logs, so a huge exp(mu + sigma²/2) and a tiny mass ratio do not make inf · 0.
            return std::exp(d.mu + 0.5 * d.sigma * d.sigma + std::log(probability_mass(shifted)) -
                            std::log(probability_mass(interval)));
        }
        case DistributionKind::categorical:
            break;
    }
    return not_a_number;
}

}  // namespace isbs
