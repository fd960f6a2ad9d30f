// reports/sobol_indices.h and campaigns/pick_freeze.h: Martinez first-order and Jansen
// total indices of the Ishigami function (a = 7, b = 0.1) from a random pick-freeze
// design, against the exact indices.
//
// Six indices are checked at once, each with a 99 % bootstrap interval, so that the
// six cover their truths together with probability ≥ 94 % (union bound) whatever the seed.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "ishigami_support.h"
#include "pick_freeze.h"
#include "sobol_indices.h"

using isbs::test::ishigami_exact;
using isbs::test::ishigami_sample;

TEST_CASE("The exact Ishigami indices are the published ones") {
    const auto exact = ishigami_exact();
    CHECK(exact.first[0] == Approx(0.314).margin(5e-4));
    CHECK(exact.first[1] == Approx(0.442).margin(5e-4));
    CHECK(exact.first[2] == 0.0);
    CHECK(exact.total[0] == Approx(0.558).margin(5e-4));
    CHECK(exact.total[2] == Approx(0.244).margin(5e-4));
}

TEST_CASE("A pick-freeze point takes A's row, B's row, or A's row with one coordinate from B") {
    const std::vector<double> design_point{1, 2, 3, 10, 20, 30};
    std::vector<double> x(3);
    isbs::pick_freeze_point(design_point, 0, x);
    CHECK(x == std::vector<double>{1, 2, 3});
    isbs::pick_freeze_point(design_point, 1, x);
    CHECK(x == std::vector<double>{10, 20, 30});
    isbs::pick_freeze_point(design_point, 3, x);
    CHECK(x == std::vector<double>{1, 20, 3});
    CHECK_THROWS_AS(isbs::pick_freeze_point(design_point, 5, x), std::invalid_argument);
    CHECK(isbs::pick_freeze_cell(23, 10).row == 3);
    CHECK(isbs::pick_freeze_cell(23, 10).block == 2);
}

TEST_CASE("Sobol' indices of the Ishigami function lie within their bootstrap intervals around the truth") {
    const auto exact = ishigami_exact();
    const auto sample = ishigami_sample(20000, 7);
    const auto estimates = isbs::sobol_indices_with_bootstrap(sample.outputs, 3, {.resamples = 400, .confidence = 0.99, .seed = 11});
    REQUIRE(estimates.size() == 3);
    for (std::size_t i = 0; i < 3; ++i) {
        INFO("input " << i + 1 << ": S = " << estimates[i].first << " [" << estimates[i].first_ci.low << ", "
                      << estimates[i].first_ci.high << "], ST = " << estimates[i].total << " ["
                      << estimates[i].total_ci.low << ", " << estimates[i].total_ci.high << "]");
        CHECK(estimates[i].first_ci.low <= exact.first[i]);
        CHECK(exact.first[i] <= estimates[i].first_ci.high);
        CHECK(estimates[i].total_ci.low <= exact.total[i]);
        CHECK(exact.total[i] <= estimates[i].total_ci.high);
        CHECK(estimates[i].first_ci.low <= estimates[i].first);
        CHECK(estimates[i].first <= estimates[i].first_ci.high);
        // Informative: every nonzero index's interval excludes 0.
        CHECK(estimates[i].total_ci.low > 0.0);
        if (i < 2) CHECK(estimates[i].first_ci.low > 0.0);
    }
    // x3 acts only through its interaction with x1: S3's interval holds 0, ST3's does not,
    // and x2 has no interaction (S2 and ST2 intervals overlap).
    CHECK(estimates[2].first_ci.low < 0.0);
    CHECK(estimates[1].first_ci.high > estimates[1].total_ci.low);
    CHECK(estimates[1].total_ci.high > estimates[1].first_ci.low);
}

TEST_CASE("Sobol' indices ignore the output's offset and scale, and are undefined for a constant output") {
    const auto sample = ishigami_sample(500, 3);
    std::vector<double> shifted(sample.outputs);
    for (double& y : shifted) y = 1000.0 + 0.01 * y;
    const auto reference = isbs::sobol_indices(sample.outputs, 3);
    const auto moved = isbs::sobol_indices(shifted, 3);
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(moved.first[i] == Approx(reference.first[i]).margin(1e-9));
        CHECK(moved.total[i] == Approx(reference.total[i]).margin(1e-9));
    }
    const std::vector<double> constant(5 * 10, 4.0);
    const auto undefined = isbs::sobol_indices_with_bootstrap(constant, 3, {.resamples = 10, .confidence = 0.9, .seed = 1});
    CHECK(std::isnan(undefined[0].first));
    CHECK(std::isnan(undefined[0].total));
    CHECK(std::isinf(undefined[0].first_ci.low));
    CHECK_THROWS_AS(isbs::sobol_indices(std::vector<double>(11, 1.0), 3), std::invalid_argument);
}
