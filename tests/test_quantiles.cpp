// reports/quantiles.h: order statistics, weighted quantiles, the distribution-free
// quantile interval (exact coverage from the binomial, and simulated on uniform
// samples from a fixed splitmix64 stream), moments against closed forms.
//
// Monte Carlo allowance as in test_intervals.cpp: 3 sd of an observed coverage
// over N = 2000 experiments at c = 0.95, 3 √(0.95 · 0.05 / 2000) = 0.0146.

#include <catch2/catch.hpp>

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "coverage_support.h"
#include "quantiles.h"

using isbs::test::kAllowance;
using isbs::test::kExperiments;
using isbs::test::kNominal;
using isbs::test::SplitMix64;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// 1, 2, …, n: each order statistic is its own rank.
std::vector<double> ranks(long n) {
    std::vector<double> values(static_cast<std::size_t>(n));
    std::iota(values.begin(), values.end(), 1.0);
    return values;
}

}  // namespace

TEST_CASE("exact_quantile: the inverse empirical CDF", "[reports][quantiles]") {
    const std::vector<double> tens{10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
    CHECK(isbs::exact_quantile(tens, 0.0) == 10);
    CHECK(isbs::exact_quantile(tens, 0.1) == 10);
    CHECK(isbs::exact_quantile(tens, 0.11) == 20);
    CHECK(isbs::exact_quantile(tens, 0.5) == 50);
    CHECK(isbs::exact_quantile(tens, 0.51) == 60);
    CHECK(isbs::exact_quantile(tens, 0.95) == 100);
    CHECK(isbs::exact_quantile(tens, 1.0) == 100);

    const std::vector<double> hundred = ranks(100);
    for (int i = 1; i <= 100; ++i) {  // i / 100 is rarely exact in binary (0.07 · 100 > 7)
        INFO("q = " << i << "/100");
        CHECK(isbs::exact_quantile(hundred, i / 100.0) == i);
    }
    CHECK(std::isnan(isbs::exact_quantile({}, 0.5)));

    const std::vector<double> unsorted{2, 1};
    const std::vector<double> with_nan{1, std::numeric_limits<double>::quiet_NaN()};
    CHECK_THROWS_AS(isbs::exact_quantile(unsorted, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(isbs::exact_quantile(with_nan, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(isbs::exact_quantile(tens, 1.5), std::invalid_argument);
}

TEST_CASE("weighted_quantile: known values, equal weights are exact_quantile", "[reports][quantiles]") {
    const std::vector<double> values{1, 2, 3, 4};
    const std::vector<double> weights{0, 0, 1, 3};
    CHECK(isbs::weighted_quantile(values, weights, 0.0) == 3);  // smallest value of positive weight
    CHECK(isbs::weighted_quantile(values, weights, 0.25) == 3);
    CHECK(isbs::weighted_quantile(values, weights, 0.26) == 4);
    CHECK(isbs::weighted_quantile(values, weights, 1.0) == 4);

    const std::vector<double> hundred = ranks(100);
    for (const double weight : {1.0, 0.1, 3.7}) {  // 0.1 and 3.7: cumulative sums are rounded
        const std::vector<double> equal(hundred.size(), weight);
        for (int i = 0; i <= 200; ++i) {
            const double q = i / 200.0;
            INFO("weight " << weight << ", q = " << q);
            CHECK(isbs::weighted_quantile(hundred, equal, q) == isbs::exact_quantile(hundred, q));
        }
    }

    const std::vector<double> zero_weights{0, 0, 0, 0};
    const std::vector<double> negative{1, -1, 1, 1};
    CHECK_THROWS_AS(isbs::weighted_quantile(values, zero_weights, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(isbs::weighted_quantile(values, negative, 0.5), std::invalid_argument);
    CHECK_THROWS_AS(isbs::weighted_quantile(values, std::vector<double>{1, 1}, 0.5), std::invalid_argument);
}

TEST_CASE("weighted_quantile: uniform samples weighted to the density 2x give its quantiles sqrt(q)",
          "[reports][quantiles]") {
    // Weights w = f/g = 2x ≤ 2: the weighted CDF at ξ has sd ≤ 2 · 0.5 / √n = 0.0032,
    // a quantile error ≤ 0.0032 / f(ξ) ≤ 0.005 for q ≥ 0.1; the tolerance is 4 times that.
    SplitMix64 random(0x5eed0101);
    const std::vector<double> sample = random.sorted_uniforms(100000);
    std::vector<double> weights(sample.size());
    std::transform(sample.begin(), sample.end(), weights.begin(), [](double x) { return 2.0 * x; });
    for (const double q : {0.1, 0.25, 0.5, 0.9, 0.99}) {
        INFO("q = " << q);
        CHECK(isbs::weighted_quantile(sample, weights, q) == Approx(std::sqrt(q)).margin(0.02));
    }
}

TEST_CASE("quantile_interval: ranks from the binomial, exact coverage at least 95 %",
          "[reports][quantiles][coverage]") {
    const isbs::Interval median = isbs::quantile_interval(ranks(100), 0.5, 0.95);  // the textbook x_(40), x_(61)
    CHECK(median.low == 40);
    CHECK(median.high == 61);

    for (const long n : {1L, 2L, 5L, 10L, 20L, 50L, 100L, 1000L}) {
        for (const double q : {0.0, 0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 1.0}) {
            const isbs::Interval bounds = isbs::quantile_interval(ranks(n), q, kNominal);
            const long l = bounds.low == -kInfinity ? 0 : static_cast<long>(bounds.low);
            const long u = bounds.high == kInfinity ? n + 1 : static_cast<long>(bounds.high);
            const boost::math::binomial_distribution<double> below(static_cast<double>(n), q);
            const auto cdf = [&](long j) { return j < 0 ? 0.0 : boost::math::cdf(below, static_cast<double>(j)); };
            INFO("n = " << n << ", q = " << q << ", ranks " << l << ", " << u);
            // P(x_(l) ≤ ξ_q ≤ x_(u)) = P(l ≤ B ≤ u − 1) for continuous data.
            CHECK(cdf(u - 1) - cdf(l - 1) >= kNominal - 1e-12);
            // Each end as tight as its α/2: one rank inwards would miss more often.
            if (l < n) CHECK(cdf(l) >= 0.025 - 1e-12);
            if (u > 1) CHECK(1.0 - cdf(u - 2) >= 0.025 - 1e-12);
        }
    }
    const isbs::Interval small = isbs::quantile_interval(ranks(20), 0.99, 0.95);
    CHECK(small.high == kInfinity);  // 20 values cannot bound the 99th percentile from above
    const isbs::Interval none = isbs::quantile_interval({}, 0.5, 0.95);
    CHECK(none.low == -kInfinity);
    CHECK(none.high == kInfinity);
    CHECK_THROWS_AS(isbs::quantile_interval(ranks(10), 0.5, 1.0), std::invalid_argument);
}

TEST_CASE("quantile_interval: simulated coverage on uniform samples", "[reports][quantiles][coverage]") {
    struct Case {
        std::size_t n;
        double q;
    };
    for (const Case c : {Case{50, 0.5}, Case{50, 0.9}, Case{20, 0.99}, Case{1000, 0.99}, Case{1000, 0.001}}) {
        SplitMix64 random(0x5eed0102);
        int covered = 0;
        int maximum_above = 0;  // how often a bound clamped to the sample maximum would hold
        for (int e = 0; e < kExperiments; ++e) {
            const std::vector<double> sample = random.sorted_uniforms(c.n);
            const isbs::Interval bounds = isbs::quantile_interval(sample, c.q, kNominal);
            covered += bounds.low <= c.q && c.q <= bounds.high ? 1 : 0;  // ξ_q = q for U(0, 1)
            maximum_above += sample.back() >= c.q ? 1 : 0;
        }
        INFO("n = " << c.n << ", q = " << c.q);
        CHECK(covered / double{kExperiments} >= kNominal - kAllowance);
        if (c.n == 20) CHECK(maximum_above / double{kExperiments} < 0.25);  // why bounds are not clamped
    }
}

TEST_CASE("moments_in_order: closed forms", "[reports][quantiles][moments]") {
    for (const long n : {2L, 10L, 1001L}) {
        const isbs::Moments m = isbs::moments_in_order(ranks(n));
        const auto size = static_cast<double>(n);
        CHECK(m.n == n);
        CHECK(m.mean == Approx((size + 1.0) / 2.0).epsilon(1e-15));
        CHECK(m.sd == Approx(std::sqrt(size * (size + 1.0) / 12.0)).epsilon(1e-14));
    }
    const std::vector<double> textbook{2, 4, 4, 4, 5, 5, 7, 9};
    CHECK(isbs::moments_in_order(textbook).mean == 5.0);
    CHECK(isbs::moments_in_order(textbook).sd == Approx(std::sqrt(32.0 / 7.0)).epsilon(1e-15));

    std::vector<double> offset = ranks(1001);  // two passes: no cancellation from 1e9
    for (double& x : offset) x += 1e9;
    CHECK(isbs::moments_in_order(offset).sd == Approx(std::sqrt(1001.0 * 1002.0 / 12.0)).epsilon(1e-12));

    SplitMix64 random(0x5eed0103);
    const isbs::Moments uniform = isbs::moments_in_order(random.sorted_uniforms(100000));
    CHECK(uniform.mean == Approx(0.5).margin(4.0 * std::sqrt(1.0 / 12.0 / 100000.0)));
    CHECK(uniform.sd == Approx(std::sqrt(1.0 / 12.0)).epsilon(0.01));

    const isbs::Moments none = isbs::moments_in_order({});
    CHECK(none.n == 0);
    CHECK(std::isnan(none.mean));
    const std::vector<double> single{4.0};
    CHECK(isbs::moments_in_order(single).mean == 4.0);
    CHECK(std::isnan(isbs::moments_in_order(single).sd));
}

TEST_CASE("weighted_moments: closed forms", "[reports][quantiles][moments]") {
    const std::vector<double> values{1, 2, 3};
    const std::vector<double> weights{1, 2, 1};  // W = 4, V = 6: sd² = 2 / (4 − 6/4)
    const isbs::Moments m = isbs::weighted_moments(values, weights);
    CHECK(m.n == 3);
    CHECK(m.mean == Approx(2.0));
    CHECK(m.sd == Approx(std::sqrt(0.8)));

    const std::vector<double> textbook{2, 4, 4, 4, 5, 5, 7, 9};
    const isbs::Moments equal = isbs::weighted_moments(textbook, std::vector<double>(textbook.size(), 0.3));
    CHECK(equal.mean == Approx(5.0).epsilon(1e-15));
    CHECK(equal.sd == Approx(std::sqrt(32.0 / 7.0)).epsilon(1e-14));

    SplitMix64 random(0x5eed0104);  // uniform samples weighted by 2x: mean 2/3, sd √(1/18)
    const std::vector<double> sample = random.sorted_uniforms(100000);
    std::vector<double> density(sample.size());
    std::transform(sample.begin(), sample.end(), density.begin(), [](double x) { return 2.0 * x; });
    const isbs::Moments tilted = isbs::weighted_moments(sample, density);
    CHECK(tilted.mean == Approx(2.0 / 3.0).margin(0.005));
    CHECK(tilted.sd == Approx(std::sqrt(1.0 / 18.0)).epsilon(0.01));

    const std::vector<double> with_infinity{1, 2, kInfinity};
    const isbs::Moments ignored = isbs::weighted_moments(with_infinity, std::vector<double>{1, 1, 0});
    CHECK(ignored.n == 2);
    CHECK(ignored.mean == 1.5);
    const isbs::Moments one = isbs::weighted_moments(values, std::vector<double>{0, 5, 0});
    CHECK(one.mean == 2.0);
    CHECK(std::isnan(one.sd));
    CHECK(std::isnan(isbs::weighted_moments(values, std::vector<double>{0, 0, 0}).mean));
    CHECK_THROWS_AS(isbs::weighted_moments(values, std::vector<double>{1, -1, 1}), std::invalid_argument);
}
