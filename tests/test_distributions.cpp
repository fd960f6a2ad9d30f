// Random streams (Philox4x64-10 keyed by seed and stream, counted by run) and the
// inverse-CDF sampling of campaign input distributions.

#include <catch2/catch.hpp>

#include <Random123/philox.h>
#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "distribution.h"
#include "random_stream.h"

namespace {

using isbs::CategoricalDistribution;
using isbs::Distribution;
using isbs::FixedDistribution;
using isbs::LogNormalDistribution;
using isbs::LogUniformDistribution;
using isbs::NormalDistribution;
using isbs::UniformDistribution;

constexpr std::uint64_t campaign_seed = 20261214;
constexpr double smallest_uniform = 0x1p-53;        // open_unit_interval(0)
constexpr double largest_uniform = 1.0 - 0x1p-53;   // open_unit_interval(2^64 − 1)

/// u_k = (k + 1/2)/n, k = 0 … n − 1: the midpoints of n equal cells of (0, 1).
std::vector<double> midpoint_grid(std::size_t n) {
    std::vector<double> grid(n);
    for (std::size_t k = 0; k < n; ++k) grid[k] = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
    return grid;
}

/// ∫₀¹ F⁻¹(u) du by the midpoint rule on n cells: the distribution's mean, deterministically.
/// The error is O(1/n²) for a bounded support (about 1e-11 relative at n = 200000 here) and
/// larger for an unbounded tail, where F⁻¹ is singular at 0 or 1.
double midpoint_mean(const Distribution& d, std::size_t n) {
    double sum = 0.0;
    for (const double u : midpoint_grid(n)) sum += isbs::sample(d, u);
    return sum / static_cast<double>(n);
}

NormalDistribution normal(double mean, double sd, std::optional<double> lower = {}, std::optional<double> upper = {}) {
    return {.mean = mean, .sd = sd, .truncation = {.lower = lower, .upper = upper}};
}

LogNormalDistribution lognormal(double mu, double sigma, std::optional<double> lower = {},
                                std::optional<double> upper = {}) {
    return {.mu = mu, .sigma = sigma, .truncation = {.lower = lower, .upper = upper}};
}

CategoricalDistribution categorical(std::vector<std::string> names, std::vector<double> weights) {
    return {.names = std::move(names), .weights = std::move(weights)};
}

/// `D` draws a category index: only a categorical does.
template <class D>
constexpr bool draws_categories = requires(const D& d) { d.category(0.5); };

}  // namespace

TEST_CASE("stream_id is FNV-1a 64 of the name", "[random_stream]") {
    static_assert(isbs::stream_id("") == 0xcbf29ce484222325ULL);
    CHECK(isbs::stream_id("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(isbs::stream_id("foobar") == 0x85944171f73967e8ULL);
    CHECK(isbs::stream_id("fault:pump-shaft-shear:present") != isbs::stream_id("fault:pump-shaft-shear:onset"));
    CHECK(isbs::stream_id("fault:2:onset") != isbs::stream_id("fault:3:onset"));
}

TEST_CASE("Philox4x64-10 matches Random123's published known-answer vectors", "[random_stream]") {
    const r123::Philox4x64 philox;
    const auto zero = philox({{0, 0, 0, 0}}, {{0, 0}});
    CHECK(zero[0] == 0x16554d9eca36314cULL);
    CHECK(zero[1] == 0xdb20fe9d672d0fdcULL);
    CHECK(zero[2] == 0xd7e772cee186176bULL);
    CHECK(zero[3] == 0x7e68b68aec7ba23bULL);
    constexpr std::uint64_t ones = ~0ULL;
    const auto all_ones = philox({{ones, ones, ones, ones}}, {{ones, ones}});
    CHECK(all_ones[0] == 0x87b092c3013fe90bULL);
    CHECK(all_ones[1] == 0x438c3c67be8d0224ULL);
    CHECK(all_ones[2] == 0x9cc7d7c69cd777b6ULL);
    CHECK(all_ones[3] == 0xa09caebf594f0ba0ULL);
}

TEST_CASE("stream word k is word k mod 4 of Philox({seed, stream}, {run, k div 4, 0, 0})", "[random_stream]") {
    const std::uint64_t stream = isbs::stream_id("input:aircraft.mass");
    const std::uint64_t run = 41;
    isbs::RandomStream random(campaign_seed, stream, run);
    const r123::Philox4x64 philox;
    for (std::uint64_t block = 0; block < 3; ++block) {
        const auto expected = philox({{run, block, 0, 0}}, {{campaign_seed, stream}});
        for (std::size_t word = 0; word < 4; ++word) CHECK(random.next_word() == expected[word]);
    }
}

TEST_CASE("open_unit_interval is exact and strictly inside (0, 1)", "[random_stream]") {
    CHECK(isbs::open_unit_interval(0) == smallest_uniform);
    CHECK(isbs::open_unit_interval(~0ULL) == largest_uniform);
    CHECK(isbs::open_unit_interval(~0ULL) < 1.0);
    CHECK(isbs::open_unit_interval(1ULL << 63) == 0.5 + 0x1p-53);
    // (2k + 1) 2^-53 is exact, so a word and its complement give u and 1 − u exactly.
    for (const std::uint64_t word : {0x0123456789abcdefULL, 0xfedcba9876543210ULL, 0x8000000000000fffULL}) {
        CHECK(isbs::open_unit_interval(word) + isbs::open_unit_interval(~word) == 1.0);
    }
}

TEST_CASE("a stream is a pure function of seed, stream and run", "[random_stream]") {
    const std::uint64_t mass = isbs::stream_id("input:aircraft.mass");
    isbs::RandomStream first(campaign_seed, mass, 7);
    isbs::RandomStream again(campaign_seed, mass, 7);
    for (int i = 0; i < 100; ++i) CHECK(first.uniform() == again.uniform());

    const double reference = isbs::RandomStream(campaign_seed, mass, 7).uniform();
    CHECK(isbs::RandomStream(campaign_seed, mass, 8).uniform() != reference);
    CHECK(isbs::RandomStream(campaign_seed, isbs::stream_id("input:runway.length"), 7).uniform() != reference);
    CHECK(isbs::RandomStream(campaign_seed + 1, mass, 7).uniform() != reference);
}

TEST_CASE("the first uniform of (seed 20261214, input:aircraft.mass, run 0) is pinned", "[random_stream]") {
    // Any change to the generator, the key/counter layout or the word-to-double map changes this.
    isbs::RandomStream random(campaign_seed, isbs::stream_id("input:aircraft.mass"), 0);
    CHECK(random.uniform() == 0.30295864119854266);
}

TEST_CASE("uniform() is inside (0, 1) with mean 1/2 and variance 1/12", "[random_stream]") {
    isbs::RandomStream random(campaign_seed, isbs::stream_id("test:uniformity"), 0);
    constexpr int draws = 1'000'000;
    double sum = 0.0, sum_of_squares = 0.0;
    bool all_inside = true;
    for (int i = 0; i < draws; ++i) {
        const double u = random.uniform();
        all_inside = all_inside && u > 0.0 && u < 1.0;
        sum += u;
        sum_of_squares += u * u;
    }
    const double mean = sum / draws;
    const double variance = sum_of_squares / draws - mean * mean;
    CHECK(all_inside);
    // Standard errors: 2.9e-4 for the mean, 7.5e-5 for the variance.
    CHECK(mean == Approx(0.5).margin(1.5e-3));
    CHECK(variance == Approx(1.0 / 12.0).margin(4e-4));
}

TEST_CASE("inverse CDFs give the known quantiles", "[distributions]") {
    CHECK(isbs::sample(FixedDistribution{.value = 5600}, 0.3) == 5600);
    CHECK(isbs::sample(UniformDistribution{.min = 2, .max = 6}, 0.25) == 3);
    CHECK(isbs::sample(LogUniformDistribution{.min = 1, .max = 100}, 0.5) == Approx(10).epsilon(1e-14));
    CHECK(isbs::sample(LogUniformDistribution{.min = 1e-6, .max = 1e-3}, 2.0 / 3.0) ==
          Approx(1e-4).epsilon(1e-13));

    const Distribution standard = normal(0, 1);
    CHECK(isbs::sample(standard, 0.975) == Approx(1.959963984540054).epsilon(1e-15));
    CHECK(isbs::sample(standard, 0.025) == Approx(-1.959963984540054).epsilon(1e-15));
    CHECK(isbs::sample(standard, 0.5) == Approx(0.0).margin(1e-15));
    CHECK(isbs::sample(standard, 0.8413447460685429) == Approx(1.0).epsilon(1e-14));  // Φ(1)
    CHECK(isbs::sample(normal(5600, 280), 0.975) == Approx(5600 + 280 * 1.959963984540054).epsilon(1e-15));

    CHECK(isbs::sample(lognormal(1, 0.5), 0.975) == Approx(std::exp(1 + 0.5 * 1.959963984540054)).epsilon(1e-14));
    CHECK(isbs::sample(lognormal(1, 0.5), 0.5) == Approx(std::exp(1.0)).epsilon(1e-15));
}

TEST_CASE("the extreme uniforms give finite samples", "[distributions]") {
    const std::vector<Distribution> distributions = {
        normal(0, 1), normal(0, 1, 0.0), normal(0, 1, 6.0), normal(0, 1, {}, -6.0), normal(0, 1, -30.0, 30.0),
        lognormal(0, 1), lognormal(0, 1, 0.0, 2.0), lognormal(0, 0.1, 2.0)};
    for (const Distribution& d : distributions) {
        INFO(isbs::describe(d));
        REQUIRE_FALSE(isbs::distribution_problem(d));
        CHECK(std::isfinite(isbs::sample(d, smallest_uniform)));
        CHECK(std::isfinite(isbs::sample(d, largest_uniform)));
        CHECK(isbs::sample(d, smallest_uniform) < isbs::sample(d, largest_uniform));
    }
}

TEST_CASE("truncated normals stay in their bounds and have the exact truncated mean", "[distributions]") {
    constexpr std::size_t cells = 200'000;
    SECTION("symmetric truncation keeps the mean") {
        const Distribution mass = normal(5600, 280, 4800.0, 6400.0);
        CHECK(isbs::distribution_mean(mass) == Approx(5600).epsilon(1e-15));
        CHECK(midpoint_mean(mass, cells) == Approx(5600).epsilon(1e-12));
    }
    SECTION("the half-normal mean is sqrt(2/pi)") {
        const Distribution half = normal(0, 1, 0.0);
        const double half_normal_mean = std::sqrt(2.0 / std::numbers::pi);
        CHECK(isbs::distribution_mean(half) == Approx(half_normal_mean).epsilon(1e-15));
        CHECK(midpoint_mean(half, cells) == Approx(half_normal_mean).epsilon(1e-6));  // unbounded above: slower
    }
    SECTION("asymmetric and one-sided truncations") {
        for (const NormalDistribution& d :
             {normal(5600, 280, 5000.0, 6000.0), normal(5600, 280, 5800.0), normal(5600, 280, {}, 5300.0)}) {
            INFO(d.describe());
            const double lower = d.truncation.lower.value_or(-std::numeric_limits<double>::infinity());
            const double upper = d.truncation.upper.value_or(std::numeric_limits<double>::infinity());
            for (const double u : midpoint_grid(1000)) {
                const double x = isbs::sample(d, u);
                CHECK((x >= lower && x <= upper));
            }
            const double tolerance = d.truncation.lower && d.truncation.upper ? 1e-10 : 1e-7;
            CHECK(midpoint_mean(d, cells) == Approx(isbs::distribution_mean(d)).epsilon(tolerance));
        }
    }
}

TEST_CASE("far upper-tail truncation [6 sd, 7 sd] is finite, inside, monotone and accurate", "[distributions]") {
    const Distribution tail = normal(0, 1, 6.0, 7.0);
    REQUIRE_FALSE(isbs::distribution_problem(tail));
    const boost::math::normal standard;
    const double q6 = boost::math::cdf(boost::math::complement(standard, 6.0));
    const double q7 = boost::math::cdf(boost::math::complement(standard, 7.0));
    double previous = 6.0;
    bool finite_inside_monotone = true;
    double worst_round_trip = 0.0;
    for (const double u : midpoint_grid(10'000)) {
        const double x = isbs::sample(tail, u);
        finite_inside_monotone = finite_inside_monotone && std::isfinite(x) && x >= previous && x <= 7.0;
        previous = x;
        // The conditional CDF at the sample gives u back: (Q(6) − Q(x)) / (Q(6) − Q(7)).
        const double u_back = (q6 - boost::math::cdf(boost::math::complement(standard, x))) / (q6 - q7);
        worst_round_trip = std::max(worst_round_trip, std::fabs(u_back - u));
    }
    CHECK(finite_inside_monotone);
    CHECK(worst_round_trip < 1e-12);
    CHECK(isbs::distribution_mean(tail) == Approx(6.1572109033782594).epsilon(1e-14));
    CHECK(midpoint_mean(tail, 200'000) == Approx(isbs::distribution_mean(tail)).epsilon(1e-10));
}

TEST_CASE("lognormal, uniform and loguniform means on a u grid", "[distributions]") {
    constexpr std::size_t cells = 200'000;
    const Distribution untruncated = lognormal(0.1, 0.2);
    CHECK(isbs::distribution_mean(untruncated) == Approx(std::exp(0.1 + 0.02)).epsilon(1e-15));
    CHECK(midpoint_mean(untruncated, cells) == Approx(std::exp(0.1 + 0.02)).epsilon(1e-6));  // unbounded

    const Distribution truncated = lognormal(0.0, 0.5, 0.8, 2.0);
    for (const double u : midpoint_grid(1000)) {
        const double x = isbs::sample(truncated, u);
        CHECK((x >= 0.8 && x <= 2.0));
    }
    CHECK(midpoint_mean(truncated, cells) == Approx(isbs::distribution_mean(truncated)).epsilon(1e-10));

    const Distribution uniform = UniformDistribution{.min = 4800, .max = 6400};
    CHECK(isbs::distribution_mean(uniform) == 5600);
    CHECK(midpoint_mean(uniform, cells) == Approx(5600).epsilon(1e-14));

    const Distribution loguniform = LogUniformDistribution{.min = 1, .max = std::numbers::e};
    CHECK(isbs::distribution_mean(loguniform) == Approx(std::numbers::e - 1).epsilon(1e-15));
    CHECK(midpoint_mean(loguniform, cells) == Approx(std::numbers::e - 1).epsilon(1e-10));
}

TEST_CASE("categorical indices on a u grid have the weights' frequencies", "[distributions]") {
    const CategoricalDistribution runway = categorical({"dry", "wet", "snow", "icy"}, {0.8, 0.15, 0.04, 0.01});
    REQUIRE_FALSE(isbs::distribution_problem(runway));
    std::vector<int> counts(4, 0);
    for (const double u : midpoint_grid(10'000)) ++counts.at(runway.category(u));
    CHECK(counts == std::vector<int>{8000, 1500, 400, 100});
    CHECK(runway.category(largest_uniform) == 3);

    const CategoricalDistribution with_impossible = categorical({"never", "a", "also never", "b", "last never"}, {0, 0.5, 0, 0.5, 0});
    REQUIRE_FALSE(isbs::distribution_problem(with_impossible));
    CHECK(with_impossible.category(smallest_uniform) == 1);
    CHECK(with_impossible.category(0.49) == 1);
    CHECK(with_impossible.category(0.51) == 3);
    CHECK(with_impossible.category(largest_uniform) == 3);

    CHECK(std::isnan(isbs::sample(runway, 0.5)));
    CHECK(std::isnan(isbs::distribution_mean(runway)));
    static_assert(draws_categories<CategoricalDistribution>);
    static_assert(!draws_categories<NormalDistribution> && !draws_categories<Distribution>);
}

TEST_CASE("distribution_problem names every impossible distribution", "[distributions]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const auto problem = [](const Distribution& d) { return isbs::distribution_problem(d).value_or("(none)"); };

    CHECK(problem(FixedDistribution{.value = nan}) == "value must be a finite number (it is nan)");
    CHECK(problem(UniformDistribution{.min = 2, .max = 2}) == "min must be below max (min 2, max 2)");
    CHECK(problem(UniformDistribution{.min = 0, .max = inf}) == "max must be a finite number (it is inf)");
    CHECK(problem(LogUniformDistribution{.min = 0, .max = 1}) ==
          "loguniform min must be positive (it is 0)");
    CHECK(problem(LogUniformDistribution{.min = 3, .max = 1}) == "min must be below max (min 3, max 1)");

    CHECK(problem(normal(0, 0)) == "standard deviation must be positive (it is 0)");
    CHECK(problem(lognormal(0, -0.5)) == "standard deviation must be positive (it is -0.5)");
    CHECK(problem(normal(-inf, 1)) == "mean must be a finite number (it is -inf)");
    CHECK(problem(lognormal(nan, 1)) == "mu must be a finite number (it is nan)");
    CHECK(problem(normal(0, 1, 2.0, 1.0)) == "truncation lower bound must be below upper bound (lower 2, upper 1)");
    CHECK(problem(normal(0, 1, 1.0, 1.0)) == "truncation lower bound must be below upper bound (lower 1, upper 1)");
    CHECK(problem(normal(0, 1, inf)) == "truncation lower bound must be a finite number (it is inf)");
    CHECK(problem(normal(0, 1, 40.0, 41.0)) == "truncation to [40, 41] leaves no probability mass");
    CHECK(problem(normal(0, 1, {}, -40.0)) == "truncation to (-inf, -40] leaves no probability mass");
    CHECK(problem(lognormal(0, 1, -2.0, -1.0)) == "truncation to [-2, -1] leaves no probability mass");

    CHECK(problem(categorical({}, {})) == "categorical needs at least one category");
    CHECK(problem(categorical({"dry", "wet"}, {1.0})) ==
          "categorical needs one weight per category (2 categories, 1 weights)");
    CHECK(problem(categorical({"dry", "wet", "dry"}, {0.5, 0.3, 0.2})) == "category dry is listed twice");
    CHECK(problem(categorical({"dry", "wet"}, {1.1, -0.1})) == "weight of wet must not be negative (it is -0.1)");
    CHECK(problem(categorical({"dry", "wet"}, {nan, 1.0})) == "weight of dry must be a finite number (it is nan)");
    CHECK(problem(categorical({"dry", "wet", "snow", "icy"}, {0.8, 0.15, 0.01, 0.01})) ==
          "categorical weights must sum to 1 (they sum to 0.97)");

    CHECK(problem(categorical({"dry", "wet"}, {0.5, 0.5 + 5e-10})) == "(none)");
    CHECK(problem(normal(0, 1, 6.0, 7.0)) == "(none)");
    CHECK(problem(lognormal(0, 1, -1.0, 2.0)) == "(none)");
}

TEST_CASE("describe gives short report text", "[distributions]") {
    CHECK(isbs::describe(FixedDistribution{.value = 5600}) == "fixed(5600)");
    CHECK(isbs::describe(UniformDistribution{.min = 4800, .max = 6400}) == "uniform(min 4800, max 6400)");
    CHECK(isbs::describe(LogUniformDistribution{.min = 1e-6, .max = 0.001}) ==
          "loguniform(min 1e-06, max 0.001)");
    CHECK(isbs::describe(normal(5600, 280)) == "normal(mean 5600, sd 280)");
    CHECK(isbs::describe(normal(5600, 280, 4800.0, 6400.0)) == "normal(mean 5600, sd 280) on [4800, 6400]");
    CHECK(isbs::describe(normal(5600, 280, 4800.0)) == "normal(mean 5600, sd 280) on [4800, inf)");
    CHECK(isbs::describe(normal(5600, 280, {}, 6400.0)) == "normal(mean 5600, sd 280) on (-inf, 6400]");
    CHECK(isbs::describe(lognormal(0, 0.25, 0.5)) == "lognormal(mu 0, sigma 0.25) on [0.5, inf)");
    CHECK(isbs::describe(categorical({"dry", "wet", "snow", "icy"}, {0.8, 0.15, 0.04, 0.01})) ==
          "categorical(dry 0.8, wet 0.15, snow 0.04, icy 0.01)");
}
