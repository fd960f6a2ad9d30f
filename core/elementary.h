#pragma once
// Portable, deterministic atan and sin for the tyre magic formula (tyre.h).
//
// Only +, −, ×, ÷, comparisons and bit operations on IEEE doubles, in a fixed
// evaluation order, round-to-nearest: the results are the same bits on every
// x86-64 machine as long as no FMA contraction is allowed (-ffp-contract=off,
// no -ffast-math). Branch-free apart from sin's range check.
//
// Polynomial coefficients: weighted Remez minimax fits of the relative error
// (mpmath, 256-bit), rounded to double; the error figures below are those of
// the rounded coefficients. Accuracy against a 64-bit-mantissa reference
// (atanl, sinl) is checked in tests/test_elementary.cpp.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace isbs::elementary {

namespace detail {

inline constexpr std::uint64_t kSignMask = 0x8000000000000000;

inline double without_sign(std::uint64_t bits, std::uint64_t sign) {
    return std::bit_cast<double>(bits ^ sign);
}

inline double flip_sign(double y, std::uint64_t sign) {
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(y) ^ sign);
}

/// atan(t) = atan(c) + atan(u), u = (t − c)/(1 + t c) = (a t + b)/(p t + q),
/// with the scaling chosen so that the numerator a t + b is exact.
struct AtanRegion {
    double a, b, p, q;
    double atan_c_hi, atan_c_lo;  ///< atan(c) = hi + lo to ~107 bits
};

/// c = 0, 1/2, 1, 3/2, ∞ on t ∈ [0, 7/16), [7/16, 11/16), [11/16, 19/16),
/// [19/16, 39/16), [39/16, ∞]; every region gives |u| < 7/16.
inline constexpr AtanRegion kAtanRegions[5] = {
    {1.0, 0.0, 0.0, 1.0, 0.0, 0.0},                                          // u = t
    {2.0, -1.0, 1.0, 2.0, 0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},      // (2t − 1)/(t + 2)
    {1.0, -1.0, 1.0, 1.0, 0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55},      // (t − 1)/(t + 1)
    {2.0, -3.0, 3.0, 2.0, 0x1.f730bd281f69bp-1, 0x1.007887af0cbbdp-56},      // (2t − 3)/(3t + 2)
    {0.0, -1.0, 1.0, 0.0, 0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},      // −1/t
};

/// atan(u) ≈ u + u z P(z), z = u², |u| ≤ 7/16: relative error < 2^-57.
inline constexpr double kAtanPoly[11] = {
    -0x1.555555555550bp-2, 0x1.999999998e89dp-3,  -0x1.2492491ff7e7bp-3, 0x1.c71c6fdce3b7bp-4,
    -0x1.745cdbd58ac67p-4, 0x1.3b0f2392f35bdp-4,  -0x1.10d623aca8473p-4, 0x1.dddf7a75762c0p-5,
    -0x1.97a803ac0a821p-5, 0x1.2b29365a3b6a5p-5,  -0x1.0aa1f0002fee6p-6,
};

/// Fast-path bound of sin: k = round(|x| 2/π) ≤ 652 < 2^10.
inline constexpr double kSinMaxArgument = 1024.0;
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
/// Adding 1.5·2^52 rounds a value in [0, 2^51) to an integer, kept in the low mantissa bits.
inline constexpr double kRoundShift = 0x1.8p52;
/// π/2 = hi + mid + lo (+ < 2^-141): hi has 43 significant bits, mid 39, so that
/// k·hi and k·mid are exact for k < 2^10.
inline constexpr double kPiOver2Hi = 0x1.921fb54442c00p+0;
inline constexpr double kPiOver2Mid = 0x1.18469898cc000p-44;
inline constexpr double kPiOver2Lo = 0x1.45c06e0e68948p-86;

/// On z = r², |r| ≤ π/4 + 2^-30:
///   [0]: sin r ≈ r + r z S(z),          relative error < 2^-57.8;
///   [1]: cos r ≈ 1 − z/2 + z² C(z),     relative error < 2^-63.6.
inline constexpr double kSinCosPoly[2][6] = {
    {-0x1.5555555555548p-3, 0x1.111111110f731p-7, -0x1.a01a019be95fdp-13, 0x1.71de35557e0ffp-19,
     -0x1.ae5e4bde4e088p-26, 0x1.5d8b78699641ep-33},
    {0x1.555555555554bp-5, -0x1.6c16c16c1503ap-10, 0x1.a01a019c95499p-16, -0x1.27e4f7f76406dp-22,
     0x1.1ee9e085e9817p-29, -0x1.8fa948822ea67p-37},
};

}  // namespace detail

/// Arctangent over all doubles, error < 1 ulp; atan(±0) = ±0, atan(±∞) = ±π/2
/// (rounded), NaN → NaN, atan(−x) = −atan(x) exactly.
///
/// Method (as fdlibm): with t = |x|, atan(t) = atan(c) + atan(u) for one of five
/// centres c (detail::kAtanRegions), then a degree-21 odd minimax polynomial for
/// atan(u), |u| < 7/16, and atan(c) added in two parts.
inline double atan(double x) {
    using namespace detail;
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t sign = bits & kSignMask;
    const double t = without_sign(bits, sign);

    const std::size_t region = std::size_t{t >= 0x1.cp-2} + std::size_t{t >= 0x1.6p-1} +
                               std::size_t{t >= 0x1.3p+0} + std::size_t{t >= 0x1.38p+1};
    const AtanRegion& g = kAtanRegions[region];
    // ∞·0 would be NaN in the numerator of the −1/t region; NaN stays NaN.
    constexpr double kMax = std::numeric_limits<double>::max();
    const double t_finite = kMax < t ? kMax : t;
    const double u = (g.a * t_finite + g.b) / (g.p * t + g.q);

    const double z = u * u;
    const double z2 = z * z;
    const double z4 = z2 * z2;
    const double z8 = z4 * z4;
    const double* c = kAtanPoly;
    const double poly = ((c[0] + c[1] * z) + z2 * (c[2] + c[3] * z)) +
                        z4 * ((c[4] + c[5] * z) + z2 * (c[6] + c[7] * z)) +
                        z8 * ((c[8] + c[9] * z) + z2 * c[10]);
    const double atan_t = g.atan_c_hi + (u + ((u * z) * poly + g.atan_c_lo));
    return flip_sign(atan_t, sign);
}

/// Sine, error < 1 ulp for |x| ≤ 1024 (the fast path); sin(±0) = ±0 and
/// sin(−x) = −sin(x) exactly there. For |x| > 1024, ±∞ and NaN it returns
/// std::sin(x), which is not bit-reproducible across C libraries.
///
/// Method: Cody–Waite reduction r = |x| − k π/2 with π/2 in three parts, the
/// first two products exact, giving r = s + c to better than 2^-126 absolute
/// (|r| ≥ 2^-60.5 for every double x ≠ 0 in range). Then sin r or cos r by
/// the quadrant k mod 4, each a degree-13/14 minimax polynomial sharing one
/// evaluation (coefficients chosen by k's parity).
inline double sin(double x) {
    using namespace detail;
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const std::uint64_t sign = bits & kSignMask;
    const double ax = without_sign(bits, sign);
    if (!(ax <= kSinMaxArgument)) return std::sin(x);

    const double shifted = ax * kTwoOverPi + kRoundShift;
    const double k = shifted - kRoundShift;
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);  // low bits: k
    const double r1 = ax - k * kPiOver2Hi;  // exact
    const double p2 = k * kPiOver2Mid;      // exact
    const double s = r1 - p2;
    const double c = ((r1 - s) - p2) - k * kPiOver2Lo;  // (r1 − s) − p2 is exact

    const double z = s * s;
    const double half_z = 0.5 * z;
    const double w = 1.0 - half_z;
    const std::size_t odd = quadrant & 1;
    const double* q = kSinCosPoly[odd];
    const double z2 = z * z;
    const double poly = ((q[0] + q[1] * z) + z2 * (q[2] + q[3] * z)) + (z2 * z2) * (q[4] + q[5] * z);
    // Even k: sin(s + c) ≈ s + (c cos s + s z S(z)), cos s ≈ w.
    // Odd k:  cos(s + c) ≈ w + ((1 − w − z/2) − c s + z z C(z)), 1 − w − z/2 exact.
    const double head = odd ? w : s;
    const double tail = odd ? ((1.0 - w) - half_z) - s * c : c * w;
    const double factor = odd ? z : s;
    const double y = head + (tail + factor * (z * poly));
    return flip_sign(y, ((quadrant << 62) & kSignMask) ^ sign);
}

}  // namespace isbs::elementary
