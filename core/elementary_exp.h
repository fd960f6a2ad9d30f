#pragma once
// Portable, deterministic exp, expm1, log, tanh and x^y for the model's hot path
// (the gas law, the brake-clearance sigmoid, the wheel-direction tanh, the step-size
// controller), in place of the C library's, generic over a double or SIMD lanes
// (lanes.h). The same rules as elementary.h: +, −, ×, ÷, comparisons and exact bit
// operations in a fixed order, no FMA, so every machine and every lane gets the
// same bits. Polynomials are the Taylor series, truncated where the next term is
// below 2^-60 of the result on the reduced range; the measured errors are tested
// against long double in tests/test_elementary.cpp.

#include <cstdint>

#include "lanes.h"

namespace isbs::elementary {

namespace detail {

inline constexpr double kLog2e = 0x1.71547652b82fep0;
/// ln 2 = kLn2Hi + kLn2Lo + O(2^-106); kLn2Hi has 11 trailing zero bits, so k·kLn2Hi is exact for |k| < 2^11.
inline constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
inline constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
inline constexpr double kShift = 0x1.8p52;  ///< adding it rounds |v| < 2^51 to an integer
inline constexpr std::uint64_t kMantissaBits = (std::uint64_t{1} << 52) - 1;
inline constexpr std::uint64_t kExponentOne = std::uint64_t{1023} << 52;

/// 2^k for an integer-valued k with −1022 ≤ k ≤ 1023, from its bits.
template <class T>
inline T power_of_two(const T& k) {
    const lanes::Bits<T> biased = lanes::to_bits<T>(k + kShift) - std::bit_cast<std::uint64_t>(kShift) + 1023;
    return lanes::from_bits<T>(biased << 52);
}

/// x = k ln 2 + r with k = round(x / ln 2) and |r| ≤ 0.347 (Cody–Waite, k·kLn2Hi exact),
/// for |x| ≤ 1025 ln 2.
template <class T>
inline void reduce_by_ln2(const T& x, T& k, T& r) {
    k = (x * kLog2e + kShift) - kShift;
    r = (x - k * kLn2Hi) - k * kLn2Lo;
}

/// e^r − 1 − r for |r| ≤ 0.35: r² (1/2! + r/3! + … + r^11/13!).
template <class T>
inline T expm1_tail(const T& r) {
    constexpr double kInverseFactorial[12] = {
        1.0 / 2,         1.0 / 6,          1.0 / 24,          1.0 / 120,          1.0 / 720,           1.0 / 5040,
        1.0 / 40320,     1.0 / 362880,     1.0 / 3628800,     1.0 / 39916800,     1.0 / 479001600,     1.0 / 6227020800};
    T sum = lanes::splat<T>(kInverseFactorial[11]);
    for (int i = 10; i >= 0; --i) sum = kInverseFactorial[i] + r * sum;
    return (r * r) * sum;
}

}  // namespace detail

/// e^x: error < 0.95 ulp (measured) for normal results; overflows to ∞ past 709.78,
/// underflows gradually to 0 below −708.4; NaN → NaN.
///
/// Method: k = round(x / ln 2), r = x − k ln 2 (Cody–Waite, |r| ≤ 0.347),
/// e^x = 2^k (1 + (r + tail(r))), with 2^k applied as two exact powers of two so
/// that results beyond the normal range round once.
template <class T>
inline T exp(const T& x) {
    using namespace detail;
    T k, r;
    reduce_by_ln2(lanes::clamp(x, -746.0, 710.0), k, r);  // NaN stays NaN
    const T mantissa = 1.0 + (r + expm1_tail(r));
    const T k_half = (k * 0.5 + kShift) - kShift;
    return (mantissa * power_of_two(k_half)) * power_of_two(k - k_half);
}

/// e^x − 1, accurate near 0 too: error < 2 ulp (measured: 1.26 for |x| ≤ 0.35, 1.74 beyond); expm1(±0) = ±0, −1 below −40,
/// ∞ past 709.78.
///
/// Method: with exp's reduction x = k ln 2 + r, e^x − 1 = 2^k q + (2^k − 1) where q =
/// e^r − 1 = r + tail(r) has no cancellation and 2^k − 1 is exact for the k that matter.
template <class T>
inline T expm1(const T& x) {
    using namespace detail;
    T k, r;
    reduce_by_ln2(lanes::clamp(x, -50.0, 710.0), k, r);  // NaN stays NaN
    const T q = r + expm1_tail(r);
    const T scale = power_of_two(k);  // k ≤ 1024: 2^1024 reads as ∞, the overflow
    const T result = scale * q + (scale - 1.0);
    return lanes::abs(x) < 0x1p-54 ? x : result;
}

/// Natural logarithm: error < 1 ulp (measured, tests/test_elementary_exp.cpp) for x > 0; log(0) = −∞, log(∞) = ∞,
/// negative and NaN → NaN.
///
/// Method (fdlibm's): x = 2^e (1 + f) with 1 + f in [√½, √2), s = f / (2 + f),
/// log(1 + f) = f − (f²/2 − s (f²/2 + R(s²))) with R the atanh series, plus e ln 2 in two parts.
template <class T>
inline T log(const T& x) {
    using namespace detail;
    using Bits = lanes::Bits<T>;
    const auto subnormal = x < 0x1p-1022;
    const T scaled = subnormal ? x * 0x1p54 : x;
    const Bits bits = lanes::to_bits(scaled);
    // 1 + f in [1, 2) from the mantissa; halved (and e raised) when above √2.
    const T m = lanes::from_bits<T>((bits & kMantissaBits) | kExponentOne);
    const auto above_sqrt2 = m > 0x1.6a09e667f3bcdp0;
    const T one_plus_f = above_sqrt2 ? m * 0.5 : m;
    const Bits biased = bits >> 52;
    const T e_biased = lanes::from_bits<T>(biased | std::bit_cast<std::uint64_t>(0x1p52)) - 0x1p52;  // exact
    const T e = (e_biased - 1023.0) - lanes::select<T>(subnormal, 54.0, 0.0) +
                lanes::select<T>(above_sqrt2, 1.0, 0.0);

    const T f = one_plus_f - 1.0;  // exact
    const T s = f / (2.0 + f);
    const T z = s * s;
    // R(z) = z (2/3 + 2z/5 + … + 2z^8/19) (|s| ≤ 0.1716: the next term is below 2^-60 of
    // log), by Estrin's scheme.
    constexpr double a[9] = {2.0 / 3, 2.0 / 5, 2.0 / 7, 2.0 / 9, 2.0 / 11, 2.0 / 13, 2.0 / 15, 2.0 / 17, 2.0 / 19};
    const T z2 = z * z;
    const T z4 = z2 * z2;
    const T low = (a[0] + a[1] * z) + z2 * (a[2] + a[3] * z);
    const T high = (a[4] + a[5] * z) + z2 * (a[6] + a[7] * z);
    const T R = z * ((low + z4 * high) + (z4 * z4) * a[8]);
    const T half_f_squared = 0.5 * f * f;
    const T result = e * kLn2Hi - ((half_f_squared - (s * (half_f_squared + R) + e * kLn2Lo)) - f);

    constexpr double kInf = std::numeric_limits<double>::infinity();
    const T special = x == 0.0 ? lanes::splat<T>(-kInf) : x == kInf ? x : lanes::splat<T>(std::numeric_limits<double>::quiet_NaN());
    return x > 0.0 && x < kInf ? result : special;
}

/// Hyperbolic tangent: error < 2.5 ulp (measured: 2.21); tanh(±0) = ±0, exactly ±1 for
/// |x| ≥ 19.1, NaN → NaN. tanh |x| = e/(e + 2) with e = expm1(2|x|).
template <class T>
inline T tanh(const T& x) {
    const T a = lanes::min(lanes::abs(x), 40.0);  // NaN stays NaN
    // From 19.1 on, e ≥ 2^54 and e/(e + 2) rounds to 1: the lanes skip the evaluation
    // when all are there (the wheel-direction factor, almost always), with the same bits.
    if (lanes::all(a >= 20.0)) return lanes::copysign(lanes::splat<T>(1.0), x);
    const T e = expm1(2.0 * a);
    return lanes::copysign(e / (e + 2.0), x);
}

/// x^y = e^(y log x) for x > 0: error below 2 (1 + |y log x|) ulp (the rounding of
/// y log x is amplified by its size), so a few ulp where the gas law uses it (|y log x| ≤ 7).
template <class T, class Y>
inline T pow_positive(const T& x, const Y& y) {
    return exp(log(x) * y);
}

}  // namespace isbs::elementary
