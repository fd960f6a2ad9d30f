// isbs::elementary::atan / sin against the long-double std::atan / std::sin (glibc's
// atanl / sinl: a 64-bit mantissa, within ~2^-11 double ulp of exact), in ulps of the
// exact result. The model needs 2 ulp; the worst cases seen in 10^8 random arguments
// are 0.59 (atan) and 0.87 ulp (sin).

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "elementary.h"
#include "ulp_support.h"

namespace {

namespace el = isbs::elementary;
using isbs::test::same_bits;
using isbs::test::step;
using isbs::test::WorstCase;

constexpr double kMaxUlp = 2.0;  // what the tyre model requires
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinSubnormal = std::numeric_limits<double>::denorm_min();
constexpr double kMinNormal = std::numeric_limits<double>::min();
constexpr double kMaxFinite = std::numeric_limits<double>::max();

double atan_of(double x) { return el::atan(x); }
long double atanl_of(long double x) { return std::atan(x); }
double sin_of(double x) { return el::sin(x); }
long double sinl_of(long double x) { return std::sin(x); }

}  // namespace

TEST_CASE("elementary::atan is within 2 ulp on a dense grid over [-1e3, 1e3]", "[elementary]") {
    WorstCase worst;
    const int n = 2'000'000;
    for (int i = 0; i <= n; ++i) worst.update(atan_of, atanl_of, -1e3 + 2e3 * i / n);
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::atan is within 2 ulp on every binade of the doubles", "[elementary]") {
    WorstCase worst;
    std::mt19937_64 rng(20240611);
    for (int e = std::numeric_limits<double>::min_exponent - 53; e < std::numeric_limits<double>::max_exponent; ++e) {
        for (int i = 0; i < 256; ++i) {
            const double mantissa = 1.0 + std::ldexp(static_cast<double>(rng() >> 11), -53);
            const double x = std::ldexp(mantissa, e);
            worst.update(atan_of, atanl_of, x);
            worst.update(atan_of, atanl_of, -x);
        }
    }
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::atan is within 2 ulp around the edges of its reduction bins", "[elementary]") {
    // The centre c switches at 2^e (1 + j/8) for 2^-5 <= t <= 2^5 (0 below, "infinity" above).
    WorstCase worst;
    for (int e = -5; e <= 5; ++e) {
        for (int j = 0; j < (e < 5 ? 8 : 1); ++j) {
            const double edge = std::ldexp(1.0 + j / 8.0, e);
            for (int i = -200; i <= 200; ++i) {
                for (const double x : {step(edge, i), edge * (1.0 + 1e-5 * i)}) {
                    worst.update(atan_of, atanl_of, x);
                    worst.update(atan_of, atanl_of, -x);
                }
            }
        }
    }
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::atan special values", "[elementary]") {
    CHECK(same_bits(el::atan(0.0), 0.0));
    CHECK(same_bits(el::atan(-0.0), -0.0));
    for (const double x : {kMinSubnormal, 3 * kMinSubnormal, kMinNormal / 3, kMinNormal, 0x1p-30, 0x1p-27}) {
        CHECK(el::atan(x) == x);
        CHECK(el::atan(-x) == -x);
    }
    CHECK(el::atan(kInf) == std::numbers::pi / 2);
    CHECK(el::atan(-kInf) == -std::numbers::pi / 2);
    CHECK(el::atan(kMaxFinite) == std::numbers::pi / 2);
    CHECK(el::atan(0x1p60) == std::numbers::pi / 2);
    CHECK(el::atan(1.0) == std::numbers::pi / 4);
    CHECK(std::isnan(el::atan(kNaN)));
    CHECK(std::isnan(el::atan(-kNaN)));
}

TEST_CASE("elementary::atan is odd", "[elementary]") {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200'000; ++i) {
        const double x = std::bit_cast<double>(rng() >> 1);  // any non-negative bit pattern
        if (std::isfinite(x)) REQUIRE(same_bits(el::atan(-x), -el::atan(x)));
    }
}

TEST_CASE("elementary::sin is within 2 ulp on a dense grid over [-10, 10]", "[elementary]") {
    WorstCase worst;
    const int n = 1'000'000;
    for (int i = 0; i <= n; ++i) worst.update(sin_of, sinl_of, -10.0 + 20.0 * i / n);
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::sin is within 2 ulp over its whole fast range |x| <= 1024", "[elementary]") {
    WorstCase worst;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> uniform(-1024.0, 1024.0);
    for (int i = 0; i < 500'000; ++i) worst.update(sin_of, sinl_of, uniform(rng));
    for (int e = -40; e < 10; ++e) {  // every binade below 1024, log-uniformly
        for (int i = 0; i < 4096; ++i) {
            const double x = std::ldexp(1.0 + std::ldexp(static_cast<double>(rng() >> 11), -53), e);
            worst.update(sin_of, sinl_of, x);
        }
    }
    worst.update(sin_of, sinl_of, 1024.0);
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::sin is within 2 ulp next to every multiple of pi/2 up to 1024", "[elementary]") {
    // The doubles nearest k·π/2 give the smallest reduced arguments (down to 2^-60.5 at k = 29).
    WorstCase worst;
    for (int k = 1; k * std::numbers::pi / 2 <= 1024.0; ++k) {
        const double x = static_cast<double>(k * std::numbers::pi_v<long double> / 2);
        for (int i = -3; i <= 3; ++i) {
            worst.update(sin_of, sinl_of, step(x, i));
            worst.update(sin_of, sinl_of, -step(x, i));
        }
        // ... and either side of the odd multiples of π/4, where the quadrant changes.
        const double y = static_cast<double>((2 * k - 1) * std::numbers::pi_v<long double> / 4);
        for (int i = -3; i <= 3; ++i) worst.update(sin_of, sinl_of, step(y, i));
    }
    INFO("worst: " << worst.ulp << " ulp at x = " << worst.at);
    CHECK(worst.ulp <= kMaxUlp);
}

TEST_CASE("elementary::sin special values and the std::sin fallback", "[elementary]") {
    CHECK(same_bits(el::sin(0.0), 0.0));
    CHECK(same_bits(el::sin(-0.0), -0.0));
    for (const double x : {kMinSubnormal, 3 * kMinSubnormal, kMinNormal / 3, kMinNormal, 0x1p-30, 0x1p-27}) {
        CHECK(el::sin(x) == x);
        CHECK(el::sin(-x) == -x);
    }
    CHECK(std::isnan(el::sin(kInf)));
    CHECK(std::isnan(el::sin(-kInf)));
    CHECK(std::isnan(el::sin(kNaN)));
    for (const double x : {step(1024.0, 1), 1e4, -3e7, 1e300, kMaxFinite}) CHECK(same_bits(el::sin(x), std::sin(x)));
}

TEST_CASE("elementary::sin is odd", "[elementary]") {
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> uniform(0.0, 1024.0);
    for (int i = 0; i < 200'000; ++i) {
        const double x = uniform(rng);
        REQUIRE(same_bits(el::sin(-x), -el::sin(x)));
    }
}
