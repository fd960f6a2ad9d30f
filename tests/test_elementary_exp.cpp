// isbs::elementary::exp, expm1, log, tanh and pow_positive against the long-double
// std:: functions, in ulps of the exact result, over the model's ranges and beyond,
// with their special values. Bounds are what was measured (given in each test) with
// a margin; the model needs a few ulp.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "elementary_exp.h"
#include "ulp_support.h"

namespace {

namespace el = isbs::elementary;
using isbs::test::same_bits;
using isbs::test::WorstCase;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The worst ulp error of f against ref over `count` uniform arguments in [lo, hi] and both ends.
template <class F, class Ref>
WorstCase worst_uniform(F f, Ref ref, double lo, double hi, int count, unsigned seed) {
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> argument(lo, hi);
    WorstCase worst;
    worst.update(f, ref, lo);
    worst.update(f, ref, hi);
    for (int i = 0; i < count; ++i) worst.update(f, ref, argument(generator));
    return worst;
}

/// The worst ulp error over arguments log-uniform in magnitude in [lo, hi] (lo > 0), both signs if `signed_`.
template <class F, class Ref>
WorstCase worst_log_uniform(F f, Ref ref, double lo, double hi, int count, unsigned seed, bool signed_) {
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> exponent(std::log(lo), std::log(hi));
    WorstCase worst;
    for (int i = 0; i < count; ++i) {
        const double x = std::exp(exponent(generator));
        worst.update(f, ref, x);
        if (signed_) worst.update(f, ref, -x);
    }
    return worst;
}

double exp_of(double x) { return el::exp(x); }
long double expl_of(long double x) { return std::exp(x); }
double expm1_of(double x) { return el::expm1(x); }
long double expm1l_of(long double x) { return std::expm1(x); }
double log_of(double x) { return el::log(x); }
long double logl_of(long double x) { return std::log(x); }
double tanh_of(double x) { return el::tanh(x); }
long double tanhl_of(long double x) { return std::tanh(x); }

}  // namespace

TEST_CASE("elementary::exp is within 1 ulp over the normal range", "[elementary]") {
    const WorstCase worst = worst_uniform(exp_of, expl_of, -708.0, 709.7, 2000000, 1);
    INFO("worst " << worst.ulp << " ulp at " << worst.at);
    CHECK(worst.ulp <= 1.0);
    const WorstCase near_zero = worst_log_uniform(exp_of, expl_of, 1e-300, 1.0, 500000, 2, true);
    INFO("near zero: worst " << near_zero.ulp << " ulp at " << near_zero.at);
    CHECK(near_zero.ulp <= 1.0);
}

TEST_CASE("elementary::exp special values, overflow and gradual underflow", "[elementary]") {
    CHECK(el::exp(0.0) == 1.0);
    CHECK(el::exp(-0.0) == 1.0);
    CHECK(isbs::test::ulp_error(el::exp(1.0), std::exp(1.0L)) <= 1.0);
    CHECK(el::exp(710.0) == kInf);
    CHECK(el::exp(kInf) == kInf);
    CHECK(el::exp(-kInf) == 0.0);
    CHECK(el::exp(-800.0) == 0.0);
    CHECK(std::isnan(el::exp(kNaN)));
    // Subnormal results round once: within 1 ulp of the subnormal grid.
    for (const double x : {-709.0, -720.0, -740.0, -744.0})
        CHECK(isbs::test::ulp_error(el::exp(x), std::exp(static_cast<long double>(x))) <= 1.0);
}

TEST_CASE("elementary::expm1 is within 2 ulp", "[elementary]") {
    const WorstCase small = worst_log_uniform(expm1_of, expm1l_of, 1e-300, 0.35, 1000000, 3, true);
    INFO("|x| <= 0.35: worst " << small.ulp << " ulp at " << small.at);
    CHECK(small.ulp <= 1.5);
    const WorstCase large = worst_uniform(expm1_of, expm1l_of, 0.35, 80.0, 500000, 4);
    const WorstCase negative = worst_uniform(expm1_of, expm1l_of, -40.0, -0.35, 500000, 5);
    INFO("x in [0.35, 80]: worst " << large.ulp << " at " << large.at << "; [-40, -0.35]: " << negative.ulp << " at "
                                   << negative.at);
    CHECK(large.ulp <= 2.0);
    CHECK(negative.ulp <= 2.0);
    CHECK(el::expm1(-45.0) == -1.0);
    CHECK(el::expm1(710.0) == kInf);
    CHECK(same_bits(el::expm1(0.0), 0.0));
    CHECK(same_bits(el::expm1(-0.0), -0.0));
}

TEST_CASE("elementary::log is within 1 ulp over all positive doubles", "[elementary]") {
    const WorstCase normal = worst_log_uniform(log_of, logl_of, 1e-307, 1e308, 2000000, 6, false);
    INFO("worst " << normal.ulp << " ulp at " << normal.at);
    CHECK(normal.ulp <= 1.0);
    const WorstCase near_one = worst_uniform(log_of, logl_of, 0.5, 2.0, 1000000, 7);
    INFO("near 1: worst " << near_one.ulp << " ulp at " << near_one.at);
    CHECK(near_one.ulp <= 1.0);
    const WorstCase subnormal = worst_log_uniform(log_of, logl_of, 5e-324, 2e-308, 100000, 8, false);
    CHECK(subnormal.ulp <= 1.0);
}

TEST_CASE("elementary::log special values", "[elementary]") {
    CHECK(same_bits(el::log(1.0), 0.0));
    CHECK(el::log(0.0) == -kInf);
    CHECK(el::log(-0.0) == -kInf);
    CHECK(el::log(kInf) == kInf);
    CHECK(std::isnan(el::log(-1.0)));
    CHECK(std::isnan(el::log(-kInf)));
    CHECK(std::isnan(el::log(kNaN)));
    CHECK(isbs::test::ulp_error(el::log(2.0), std::log(2.0L)) <= 1.0);
}

TEST_CASE("elementary::tanh is within 2.5 ulp, odd, and exactly ±1 in saturation", "[elementary]") {
    const WorstCase small = worst_log_uniform(tanh_of, tanhl_of, 1e-300, 0.175, 1000000, 9, true);
    const WorstCase mid = worst_uniform(tanh_of, tanhl_of, -20.0, 20.0, 1000000, 10);
    INFO("|x| <= 0.175: worst " << small.ulp << " at " << small.at << "; |x| <= 20: " << mid.ulp << " at " << mid.at);
    CHECK(small.ulp <= 2.5);
    CHECK(mid.ulp <= 2.5);
    // The formula itself gives exactly 1 from 19.1 on (the shortcut from 20 must not change a bit).
    for (double x = 19.1; x < 21.0; x = std::nextafter(x + 1e-4, kInf)) {
        const double e = el::expm1(2.0 * x);
        REQUIRE(e / (e + 2.0) == 1.0);
        REQUIRE(el::tanh(x) == 1.0);
    }
    for (const double x : {19.1, 25.0, 1e6, kInf}) {
        CHECK(el::tanh(x) == 1.0);
        CHECK(el::tanh(-x) == -1.0);
    }
    CHECK(same_bits(el::tanh(0.0), 0.0));
    CHECK(same_bits(el::tanh(-0.0), -0.0));
    CHECK(std::isnan(el::tanh(kNaN)));
    std::mt19937_64 generator(12);
    std::uniform_real_distribution<double> argument(-25.0, 25.0);
    for (int i = 0; i < 10000; ++i) {
        const double x = argument(generator);
        REQUIRE(same_bits(el::tanh(-x), -el::tanh(x)));
    }
}

TEST_CASE("elementary::pow_positive is within 2 (1 + |y log x|) ulp on the gas law's range", "[elementary]") {
    // (p0/p_s)^(1/κ): p0/p_s in (0, 1], 1/κ from 1/1.67 to 1.
    std::mt19937_64 generator(13);
    std::uniform_real_distribution<double> ratio(1e-3, 1.0), exponent(0.6, 1.0);
    double worst_excess = 0.0;
    for (int i = 0; i < 500000; ++i) {
        const double x = ratio(generator), y = exponent(generator);
        const long double exact = std::pow(static_cast<long double>(x), static_cast<long double>(y));
        const double error = isbs::test::ulp_error(el::pow_positive(x, y), exact);
        worst_excess = std::max(worst_excess, error / (1.0 + std::fabs(y * std::log(x))));
    }
    INFO("worst error / (1 + |y log x|) = " << worst_excess);
    CHECK(worst_excess <= 2.0);
}
