#pragma once
// Errors in ulps against a long-double reference (glibc's *l functions: a 64-bit
// mantissa, within ~2^-11 double ulp of exact), for the elementary-function tests.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace isbs::test {

/// |got − ref| in units of the double ulp at ref (2^-1074 below the normal range).
inline double ulp_error(double got, long double ref) {
    const int exponent = std::max(std::ilogb(ref), std::numeric_limits<double>::min_exponent - 1);
    return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / std::ldexp(1.0L, exponent - 52));
}

/// Largest ulp error of f against ref over a set of arguments, and where it occurs.
struct WorstCase {
    double ulp = 0.0;
    double at = 0.0;
    template <class F, class Ref>
    void update(F f, Ref ref, double x) {
        const double e = ulp_error(f(x), ref(static_cast<long double>(x)));
        if (!(e <= ulp)) {  // also records a NaN error
            ulp = e;
            at = x;
        }
    }
};

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// The double `steps` representable values away from x.
inline double step(double x, int steps) {
    for (; steps > 0; --steps) x = std::nextafter(x, std::numeric_limits<double>::infinity());
    for (; steps < 0; ++steps) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
    return x;
}

}  // namespace isbs::test
