// campaigns/subset_simulation.h and reports/subset_estimate.h on the linear limit
// state g(u) = Σ_j u_j / √d ≥ β in d standard normal dimensions: g(U) ~ N(0, 1), so
// P = Φ(−β) exactly; β = 4.753 gives P = 1.0e-6.

#include <catch2/catch.hpp>

#include <boost/math/distributions/normal.hpp>

#include <cmath>
#include <span>
#include <vector>

#include "quantiles.h"
#include "subset_estimate.h"
#include "subset_simulation.h"

namespace {

constexpr double beta = 4.753;

isbs::BatchResponse linear_limit_state(std::size_t dimensions) {
    return [dimensions](std::span<const double> points, std::span<double> responses) {
        for (std::size_t k = 0; k < responses.size(); ++k) {
            double sum = 0.0;
            for (std::size_t j = 0; j < dimensions; ++j) sum += points[k * dimensions + j];
            responses[k] = sum / std::sqrt(static_cast<double>(dimensions));
        }
    };
}

double exact_probability() { return boost::math::cdf(boost::math::complement(boost::math::normal(), beta)); }

}  // namespace

TEST_CASE("Subset simulation estimates P = 1e-6 of a linear limit state within 3 CoV in 2 to 10 dimensions") {
    const double exact = exact_probability();
    CHECK(exact == Approx(1.0e-6).epsilon(0.01));
    for (std::size_t d : {2u, 5u, 10u}) {
        const auto run = isbs::subset_simulation(d, beta, linear_limit_state(d), {.samples_per_level = 1000, .seed = 17});
        const auto estimate = isbs::subset_estimate(run);
        INFO("d = " << d << ": P = " << estimate.probability << ", CoV = " << estimate.cov << ", levels "
                    << estimate.level_probabilities.size() << ", evaluations " << estimate.evaluations);
        REQUIRE(estimate.finished);
        CHECK(std::abs(estimate.probability - exact) <= 3.0 * estimate.cov * estimate.probability);
        // log10(1e-6) / log10(0.1) = 6 levels, give or take one; each after the first costs
        // at most N − N_c = 900 new landings.
        const auto levels = static_cast<long>(estimate.level_probabilities.size());
        CHECK(levels >= 5);
        CHECK(levels <= 7);
        CHECK(estimate.evaluations <= 1000 + (levels - 1) * 900);
        CHECK(estimate.cov > 0.1);
        CHECK(estimate.cov < 0.6);
        for (std::size_t l = 0; l + 1 < estimate.thresholds.size(); ++l)
            CHECK(estimate.thresholds[l] < estimate.thresholds[l + 1]);
        CHECK(estimate.thresholds.back() == beta);
    }
}

namespace {

struct Repetitions {
    double empirical_cov;    ///< sd(P̂) / mean(P̂) over the runs
    double lower_bound_cov;  ///< RMS over the runs of √(Σ_ℓ δ_ℓ²), levels uncorrelated
    double upper_bound_cov;  ///< RMS over the runs of Σ_ℓ δ_ℓ, levels fully correlated
    double mean;
    double sd;
};

Repetitions repeat_subset(std::size_t d, double threshold, long n, int runs) {
    std::vector<double> estimates;
    double lower = 0.0, upper = 0.0;
    for (int r = 0; r < runs; ++r) {
        const auto estimate = isbs::subset_estimate(isbs::subset_simulation(
            d, threshold, linear_limit_state(d), {.samples_per_level = n, .seed = static_cast<std::uint64_t>(1000 + r)}));
        estimates.push_back(estimate.probability);
        double sum = 0.0;
        for (double delta : estimate.level_covs) sum += delta;
        lower += estimate.cov * estimate.cov / runs;
        upper += sum * sum / runs;
    }
    const auto moments = isbs::moments_in_order(estimates);
    return {moments.sd / moments.mean, std::sqrt(lower), std::sqrt(upper), moments.mean, moments.sd};
}

}  // namespace

TEST_CASE("The subset CoV formula matches the spread of repeated subset simulations") {
    // R = 200 independent runs; the empirical CoV of R runs has a relative sampling error
    // of about 1/√(2R) = 5 % (more for a skewed P̂).
    constexpr int runs = 200;
    SECTION("two levels: the within-level chain correlation (γ) is the whole story") {
        const auto r = repeat_subset(2, 2.0, 1000, runs);
        INFO("empirical CoV " << r.empirical_cov << ", formula " << r.lower_bound_cov);
        CHECK(r.empirical_cov / r.lower_bound_cov == Approx(1.0).margin(0.2));
        // Without γ the formula would be √((1 − p)/(N p)) per level: clearly too small.
        CHECK(r.lower_bound_cov > 1.2 * std::sqrt(0.9 / 100.0 + (1.0 - 0.23) / (1000.0 * 0.23)));
    }
    SECTION("P = 1e-6: between Au and Beck's bounds for uncorrelated and fully correlated levels") {
        const auto r = repeat_subset(10, beta, 1000, runs);
        INFO("empirical CoV " << r.empirical_cov << ", bounds [" << r.lower_bound_cov << ", " << r.upper_bound_cov << "]");
        CHECK(r.empirical_cov > 0.8 * r.lower_bound_cov);
        CHECK(r.empirical_cov < 1.2 * r.upper_bound_cov);
        // Nearly unbiased: the mean of the runs within 3 standard errors of the truth.
        CHECK(std::abs(r.mean - exact_probability()) < 3.0 * r.sd / std::sqrt(runs));
    }
}

TEST_CASE("Subset simulation is a function of its seed and rejects bad settings") {
    const auto a = isbs::subset_estimate(isbs::subset_simulation(3, 3.0, linear_limit_state(3), {.samples_per_level = 200, .seed = 5}));
    const auto b = isbs::subset_estimate(isbs::subset_simulation(3, 3.0, linear_limit_state(3), {.samples_per_level = 200, .seed = 5}));
    const auto c = isbs::subset_estimate(isbs::subset_simulation(3, 3.0, linear_limit_state(3), {.samples_per_level = 200, .seed = 6}));
    CHECK(a.probability == b.probability);
    CHECK(a.cov == b.cov);
    CHECK(a.probability != c.probability);
    CHECK_THROWS_AS(isbs::subset_simulation(3, 3.0, linear_limit_state(3), {.samples_per_level = 105, .level_probability = 0.1}),
                    std::invalid_argument);
    CHECK_THROWS_AS(isbs::subset_simulation(0, 3.0, linear_limit_state(3), {}), std::invalid_argument);
    // A threshold out of reach within max_levels: an unfinished run.
    const auto unfinished = isbs::subset_estimate(
        isbs::subset_simulation(2, 20.0, linear_limit_state(2), {.samples_per_level = 100, .max_levels = 3, .seed = 1}));
    CHECK_FALSE(unfinished.finished);
    CHECK(unfinished.level_probabilities.size() == 3);
}
