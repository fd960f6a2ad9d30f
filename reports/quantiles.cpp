#include "quantiles.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace isbs {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The relative allowance for a rank or cumulative weight that misses q n (q W)
/// only by the rounding of q.
constexpr double kRankTolerance = 8.0 * std::numeric_limits<double>::epsilon();

void require(bool condition, const char* message) {
    if (!condition) throw std::invalid_argument(message);
}

void require_level(double q) { require(q >= 0.0 && q <= 1.0, "quantile level must be in [0, 1]"); }

/// Non-decreasing and free of NaN (every comparison with a NaN is false).
void require_sorted(std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const bool ordered = i == 0 ? values[i] == values[i] : values[i] >= values[i - 1];
        require(ordered, "values must be sorted ascending and not NaN");
    }
}

void require_weights(std::span<const double> values, std::span<const double> weights) {
    require(values.size() == weights.size(), "one weight per value");
    for (const double w : weights) require(std::isfinite(w) && w >= 0.0, "weights must be finite and >= 0");
}

/// The smallest j in [0, n] with at_least(j) true, for a predicate that is false
/// then true and true at n (bisection: O(log n) calls).
template <class Predicate>
long first_true(long n, Predicate at_least) {
    long low = 0;
    long high = n;
    while (low < high) {
        const long middle = low + (high - low) / 2;
        if (at_least(middle)) {
            high = middle;
        } else {
            low = middle + 1;
        }
    }
    return low;
}

}  // namespace

double exact_quantile(std::span<const double> sorted, double q) {
    require_level(q);
    require_sorted(sorted);
    if (sorted.empty()) return kNaN;
    double rank = static_cast<double>(sorted.size()) * q;
    const double nearest_integer = std::round(rank);
    if (std::fabs(rank - nearest_integer) <= kRankTolerance * rank) rank = nearest_integer;
    const auto r = static_cast<std::size_t>(std::max(1.0, std::ceil(rank)));
    return sorted[r - 1];
}

double weighted_quantile(std::span<const double> sorted_values, std::span<const double> weights_in_same_order,
                         double q) {
    require_level(q);
    require_sorted(sorted_values);
    require_weights(sorted_values, weights_in_same_order);
    double total = 0.0;
    for (const double w : weights_in_same_order) total += w;
    require(total > 0.0, "total weight must be > 0");
    const double threshold = q * total * (1.0 - kRankTolerance);
    double cumulative = 0.0;
    for (std::size_t i = 0; i < sorted_values.size(); ++i) {
        cumulative += weights_in_same_order[i];
        if (cumulative > 0.0 && cumulative >= threshold) return sorted_values[i];
    }
    return sorted_values.back();  // reached only through rounding of the threshold
}

Interval quantile_interval(std::span<const double> sorted, double q, double confidence) {
    require_level(q);
    require(confidence > 0.0 && confidence < 1.0, "confidence must be in (0, 1)");
    require_sorted(sorted);
    const double tail = 0.5 * (1.0 - confidence);
    const auto n = static_cast<long>(sorted.size());
    const boost::math::binomial_distribution<double> below(static_cast<double>(n), q);
    const long lower_rank =
        first_true(n, [&](long j) { return boost::math::cdf(below, static_cast<double>(j)) >= tail; });
    const long upper_index = first_true(n, [&](long j) {
        return boost::math::cdf(boost::math::complement(below, static_cast<double>(j))) <= tail;
    });  // u − 1: the 0-based index of x_(u)
    return {lower_rank == 0 ? -kInfinity : sorted[static_cast<std::size_t>(lower_rank - 1)],
            upper_index == n ? kInfinity : sorted[static_cast<std::size_t>(upper_index)]};
}

Moments moments_in_order(std::span<const double> values) {
    const auto n = static_cast<long>(values.size());
    if (n == 0) return {0, kNaN, kNaN};
    double sum = 0.0;
    for (const double x : values) sum += x;
    const double mean = sum / static_cast<double>(n);
    if (n < 2) return {n, mean, kNaN};
    double squares = 0.0;
    for (const double x : values) squares += (x - mean) * (x - mean);
    return {n, mean, std::sqrt(squares / static_cast<double>(n - 1))};
}

Moments weighted_moments(std::span<const double> values, std::span<const double> weights) {
    require_weights(values, weights);
    long positive = 0;
    double total = 0.0;
    double total_of_squares = 0.0;
    double weighted_sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (weights[i] == 0.0) continue;  // ignored entirely, even when the value is not finite
        ++positive;
        total += weights[i];
        total_of_squares += weights[i] * weights[i];
        weighted_sum += weights[i] * values[i];
    }
    if (positive == 0) return {0, kNaN, kNaN};
    const double mean = weighted_sum / total;
    if (positive < 2) return {positive, mean, kNaN};
    double squares = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (weights[i] > 0.0) squares += weights[i] * (values[i] - mean) * (values[i] - mean);
    }
    return {positive, mean, std::sqrt(squares / (total - total_of_squares / total))};
}

}  // namespace isbs
