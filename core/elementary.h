#pragma once
// Portable, deterministic atan and sin for the tyre magic formula (tyre.h), in
// place of the C library's, generic over a double or SIMD lanes (lanes.h): each
// lane computes exactly what the double version computes.
//
// Only +, −, ×, ÷, comparisons, integer operations and the exact sign-bit
// operations std::fabs / std::copysign (inlined, no libm call), in a fixed order
// under round-to-nearest: the results are the same bits on every x86-64 machine
// and compiler that keeps IEEE semantics and does not contract a·b + c into an
// FMA (-ffp-contract=off, no -ffast-math). No long double, no FMA.
//
// Polynomials: Remez minimax fits of the relative error (mpmath, 256 bits),
// coefficients rounded to double; the stated approximation errors are those of
// the rounded coefficients. Tables: atan(c) rounded to a double-double hi + lo.
// Errors in ulps are against a long-double reference (tests/test_elementary.cpp).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "lanes.h"

namespace isbs::elementary {

namespace detail {

/// Bins of t = |x| ≥ 0: bin = (biased exponent · 8 + top three mantissa bits of t) − kAtanBinOffset.
/// Bins 1 … 80 split [2^-5, 2^5), eight to a binade; bin < 1 means t < 2^-5, bin > 80 means t ≥ 2^5.
inline constexpr std::int64_t kAtanBinOffset = ((1023 - 5) << 3) - 1;
inline constexpr std::int64_t kAtanLastBin = 81;
inline constexpr std::uint64_t kAtanBinMask = ~((std::uint64_t{1} << 49) - 1);  // exponent, 3 mantissa bits
inline constexpr std::uint64_t kAtanBinHalf = std::uint64_t{1} << 48;            // the 4th mantissa bit
/// Centre for t ≥ 2^5: (t − c)/(1 + t c) is −1/t to a few ulps, and atan(c) is π/2 to 2^-600.
inline constexpr double kAtanHugeCentre = 0x1p600;

/// atan(c) = hi + lo (to ~107 bits) for the centre c of each bin: [0] c = 0;
/// [1 + 8 i + j] c = 2^(i−5) (1 + (2j + 1)/16), the middle of its bin; [81] c = kAtanHugeCentre.
struct AtanOfCentre {
    double hi, lo;
};
inline constexpr AtanOfCentre kAtanOfCentre[kAtanLastBin + 1] = {
    {0x0.0p+0, 0x0.0p+0},
    {0x1.0fe66da9b94eep-5, -0x1.164e77d4eb175p-60},
    {0x1.2fdc4e3737dddp-5, -0x1.1e5e438d0ba04p-59},
    {0x1.4fcfd072dff79p-5, 0x1.6d85bec38d078p-59},
    {0x1.6fc0b4f27d5bbp-5, 0x1.119ab07e9c009p-62},
    {0x1.8faebc6b17abap-5, 0x1.adf473cc8d797p-59},
    {0x1.af99a7b3dd42fp-5, 0x1.a756ffaab786ep-59},
    {0x1.cf8137c90a177p-5, 0x1.e0567596f063fp-59},
    {0x1.ef652dceca4dcp-5, -0x1.4eb116f8ea623p-61},
    {0x1.0f99ea71d52a7p-4, -0x1.2069feec3624fp-61},
    {0x1.2f719318a4a9ap-4, 0x1.3fd1779b9801fp-63},
    {0x1.4f3fd677292fbp-4, 0x1.008d36264979ep-59},
    {0x1.6f03bdcea4b0dp-4, -0x1.3f00e512fa17dp-60},
    {0x1.8ebc54478fb28p-4, 0x1.732880cad24ccp-59},
    {0x1.ae68a71c722b8p-4, 0x1.c014e6910b9dbp-59},
    {0x1.ce07c5c3cca32p-4, 0x1.138e6425918a7p-59},
    {0x1.ed98c2190043bp-4, -0x1.3a598592c7b13p-61},
    {0x1.0e6adccf40882p-3, -0x1.d71a31bb98d0dp-57},
    {0x1.2dcbdb2fba1ffp-3, 0x1.8f28705561534p-58},
    {0x1.4d087a9da4f17p-3, 0x1.1f323f1adf158p-57},
    {0x1.6c1d4898933d9p-3, -0x1.2954a7603c427p-58},
    {0x1.8b06ee2879c29p-3, -0x1.118cd30308c4fp-57},
    {0x1.a9c231b403279p-3, 0x1.0e8bbe89cca85p-57},
    {0x1.c84bf8a742e6ep-3, -0x1.95bdd0682ea26p-58},
    {0x1.e6a148e96ec4dp-3, 0x1.866b22029f765p-57},
    {0x1.09dc597d86362p-2, 0x1.62e47390cb865p-56},
    {0x1.278372057ef46p-2, -0x1.077cdd36dfc81p-56},
    {0x1.44aa436c2af0ap-2, -0x1.5d5e43c55b3bap-56},
    {0x1.614840309cfe2p-2, -0x1.a725715711f00p-56},
    {0x1.7d5604b63b3f7p-2, 0x1.69c885c2b249ap-56},
    {0x1.98cd5454d6b18p-2, 0x1.9e6c988fd0a77p-56},
    {0x1.b3a911da65c6cp-2, 0x1.ae187b1ca5040p-56},
    {0x1.cde53432c1351p-2, -0x1.a2cfa4418f1adp-56},
    {0x1.f40dd0b541418p-2, -0x1.a3992dc382a23p-57},
    {0x1.1255d9bfbd2a9p-1, -0x1.2bdaee1c0ee35p-58},
    {0x1.2958e59308e31p-1, -0x1.09e73b0c6c087p-56},
    {0x1.3f13fb89e96f4p-1, 0x1.ecf8b492644f0p-56},
    {0x1.538f57b89061fp-1, -0x1.1bb74abda520cp-55},
    {0x1.66d663923e087p-1, -0x1.6ea6febe8bbbap-56},
    {0x1.78f6bbd5d315ep-1, 0x1.406a089803740p-55},
    {0x1.89ff5ff57f1f8p-1, -0x1.55b9a5e177a1bp-55},
    {0x1.a1a25f2c82506p-1, -0x1.8b4c3611182fcp-57},
    {0x1.bde70ed439fe7p-1, -0x1.a2b56372c05efp-56},
    {0x1.d6e57cf4f0acap-1, -0x1.763b9456ae66ep-55},
    {0x1.ed0d97c9041c9p-1, -0x1.2629e3b5da490p-58},
    {0x1.006132e34d617p+0, 0x1.b343dfa868d93p-54},
    {0x1.092ce471853ccp+0, 0x1.269f9b3e200c2p-55},
    {0x1.110eb007f39f7p+0, -0x1.12b2ff85e5500p-54},
    {0x1.1825f074030d9p+0, -0x1.9523f0af0d3b5p-58},
    {0x1.21862f3fade36p+0, 0x1.4887628d68748p-54},
    {0x1.2c1a241d66dc3p+0, 0x1.82b2d58b6a8e9p-54},
    {0x1.34f1fbb19eb09p+0, 0x1.80d79b4cf61d5p-55},
    {0x1.3c6e650b38047p+0, 0x1.6b63b358e746dp-54},
    {0x1.42d70411f9ec1p+0, 0x1.2b08db7f10896p-55},
    {0x1.4861b4cfbe710p+0, -0x1.567d3d25932d1p-57},
    {0x1.4d378c1999a0dp+0, -0x1.c857a639541c8p-57},
    {0x1.51784fa1544bap+0, -0x1.236e3c857c019p-54},
    {0x1.56f6f33a3e6a7p+0, -0x1.df6edd6f1ec3bp-56},
    {0x1.5d013c41adabdp+0, 0x1.f82bba194dd5dp-54},
    {0x1.61f06c6a92b89p+0, -0x1.487d50bceb1a5p-55},
    {0x1.660b02c736a06p+0, -0x1.acb6afb332a0fp-56},
    {0x1.698213a9d5053p+0, -0x1.b9839085189e3p-54},
    {0x1.6c78c7edeb195p+0, 0x1.9239ad620ffe2p-54},
    {0x1.6f08f07435fecp+0, -0x1.957a7170df016p-55},
    {0x1.7145eac2088a4p+0, -0x1.fda5797b32a0bp-54},
    {0x1.7424de90454d4p+0, -0x1.3a75d182e1a5fp-54},
    {0x1.77467e364f601p+0, -0x1.bfda44f3537b8p-54},
    {0x1.79d0f3fad1c92p+0, 0x1.38727dc4fb7d1p-55},
    {0x1.7beb396c5699ap+0, -0x1.3dc969c7e2365p-55},
    {0x1.7daff85a63058p+0, 0x1.1ee9bcca84eb2p-54},
    {0x1.7f320a0f9f587p+0, 0x1.38dbb20936502p-56},
    {0x1.807f2112987c7p+0, 0x1.178e474ec8c66p-54},
    {0x1.81a16e43f190bp+0, -0x1.e6b0733383ad4p-54},
    {0x1.831516233f561p+0, -0x1.7927ffec5f9dcp-54},
    {0x1.84a99fe25186bp+0, 0x1.494c8619d0bbcp-54},
    {0x1.85f14d43d81bep+0, 0x1.bf8770a76afafp-58},
    {0x1.87001c35928d4p+0, -0x1.b4ba860ada728p-54},
    {0x1.87e3aa32878aep+0, -0x1.9b0e3c3bbc6cfp-54},
    {0x1.88a58ec949d14p+0, 0x1.b07443dd06ad8p-54},
    {0x1.894cbdb6bedfcp+0, -0x1.ffb5195f35c00p-60},
    {0x1.89de605acdbb3p+0, -0x1.e2ac570eac042p-54},
    {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
};

/// atan(u) ≈ u + u z P(z), z = u², for |u| ≤ 1/32: relative error < 2^-62.
inline constexpr double kAtanPoly[4] = {-0x1.55555555554edp-2, 0x1.99999997a1250p-3, -0x1.2492315754617p-3,
                                        0x1.c639c8cf26d9bp-4};

/// Fast-path bound of sin: k = round(|x| 2/π) ≤ 652 < 2^10.
inline constexpr double kSinMaxArgument = 1024.0;
/// Below this, sin x = x (1 − x²/6 + …) rounds to x.
inline constexpr double kSinTiny = 0x1p-26;
/// k = round(|x| 2/π) by adding 1.5·2^52, which rounds a value in [0, 2^51) to an
/// integer and leaves it in the low mantissa bits; π/2 = hi + mid + lo + O(2^-141), where hi
/// has 43 significant bits and mid 39, so that k·hi and k·mid are exact for k < 2^10.
inline constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
inline constexpr double kRoundShift = 0x1.8p52;
inline constexpr double kPiOver2Hi = 0x1.921fb54442c00p+0;
inline constexpr double kPiOver2Mid = 0x1.18469898cc000p-44;
inline constexpr double kPiOver2Lo = 0x1.45c06e0e68948p-86;

/// For z = r², |r| ≤ π/4 + 2^-30:
///   [0] sin r ≈ r + r z S(z),       relative error < 2^-57.8;
///   [1] cos r ≈ 1 − z/2 + z² C(z),  relative error < 2^-63.6.
inline constexpr double kSinCosPoly[2][6] = {
    {-0x1.5555555555548p-3, 0x1.111111110f731p-7, -0x1.a01a019be95fdp-13, 0x1.71de35557e0ffp-19,
     -0x1.ae5e4bde4e088p-26, 0x1.5d8b78699641ep-33},
    {0x1.555555555554bp-5, -0x1.6c16c16c1503ap-10, 0x1.a01a019c95499p-16, -0x1.27e4f7f76406dp-22,
     0x1.1ee9e085e9817p-29, -0x1.8fa948822ea67p-37},
};


/// Lane by lane: the table entry table[index] of each lane (a gather).
template <class T>
inline T gather(const AtanOfCentre* table, const lanes::Bits<T>& index, double AtanOfCentre::*part) {
    if constexpr (std::is_same_v<T, double>) {
        return table[index].*part;
    } else {
        T v;
        for (int i = 0; i < lanes::kWidth<T>; ++i) v[i] = table[index[i]].*part;
        return v;
    }
}

}  // namespace detail

/// Arctangent of any double: error < 0.6 ulp (measured); atan(±0) = ±0,
/// atan(±∞) = ±π/2 rounded, NaN → NaN, and atan(−x) = −atan(x) exactly.
///
/// Method: for t = |x| and the centre c of t's bin (read off t's leading bits),
/// atan(t) = atan(c) + atan(u) with u = (t − c)/(1 + t c), |u| ≤ 1/32 (t − c is
/// exact inside the bins); atan(u) is a degree-9 odd minimax polynomial and
/// atan(c) comes from a table, added as hi + lo. Branch-free.
template <class T>
inline T atan(const T& x) {
    using namespace detail;
    using Bits = lanes::Bits<T>;
    const T t = lanes::abs(x);
    const Bits bits = lanes::to_bits(t);
    // The bin from t's leading bits (t ≥ 0, so its bits order like t): bins 1 … 80, below
    // bin 1 (t < 2^-5) and from kAtanLastBin on (t ≥ 2^5, ∞ and NaN included).
    constexpr std::uint64_t kFirstBinBits = std::uint64_t{kAtanBinOffset + 1} << 49;
    constexpr std::uint64_t kLastBinBits = std::uint64_t{kAtanBinOffset + kAtanLastBin} << 49;
    const Bits bin = (bits >> 49) - std::uint64_t{kAtanBinOffset};
    const auto below_bins = bits < kFirstBinBits;
    const auto above_bins = bits >= kLastBinBits;

    // c = the middle of the bin (t's leading bits followed by a one), 0 below the bins and
    // kAtanHugeCentre above them.
    const Bits zero = bits - bits;
    const Bits c_bits = below_bins ? zero
                        : above_bins ? zero + std::bit_cast<std::uint64_t>(kAtanHugeCentre)
                                     : (bits & kAtanBinMask) | kAtanBinHalf;
    const T c = lanes::from_bits<T>(c_bits);
    const Bits index = below_bins ? zero : above_bins ? zero + std::uint64_t{kAtanLastBin} : bin;
    const T atan_c_hi = gather<T>(kAtanOfCentre, index, &AtanOfCentre::hi);
    const T atan_c_lo = gather<T>(kAtanOfCentre, index, &AtanOfCentre::lo);
    constexpr double kMax = std::numeric_limits<double>::max();
    const T t_finite = lanes::min(t, kMax);  // t = ∞ would give ∞/∞; NaN stays NaN
    const T u = (t_finite - c) / (1.0 + t_finite * c);

    // head + head_err = atan_c.hi + u exactly (Fast2Sum: |atan_c.hi| ≥ |u| or atan_c.hi = 0).
    const T head = atan_c_hi + u;
    const T head_err = (atan_c_hi - head) + u;
    const T z = u * u;
    const T uz = u * z;
    const double* p = kAtanPoly;
    const T tail = uz * (p[0] + p[1] * z) + (uz * (z * z)) * (p[2] + p[3] * z);  // u z P(z)
    return lanes::copysign(head + ((head_err + atan_c_lo) + tail), x);
}

/// Sine: error < 0.9 ulp (measured) for |x| ≤ 1024, with sin(±0) = ±0 and
/// sin(−x) = −sin(x) exactly there. For |x| > 1024, ±∞ and NaN it returns
/// std::sin(x): accurate, but not bit-reproducible across C libraries.
///
/// Method: r = |x| − k π/2 = s + c with k = round(|x| 2/π), by Cody–Waite with π/2
/// in three parts and the first two products exact, to a relative 2^-69 (|r| ≥
/// 2^-60.5 for all doubles in range, the closest at x ≈ 29 π/2); for k = 0 it is
/// exactly s = |x|, c = 0. Then ±sin r or ±cos r by k mod 4, from degree-13 / 14
/// minimax polynomials sharing one evaluation. Branch-free in range.
template <class T>
inline T sin(const T& x) {
    using namespace detail;
    const T ax = lanes::abs(x);
    const auto out_of_range = !(ax <= kSinMaxArgument);
    if (lanes::any(out_of_range)) {
        if constexpr (std::is_same_v<T, double>) {
            return std::sin(x);
        } else {
            T in_range_x = out_of_range ? lanes::splat<T>(0.0) : x;
            T result = sin(in_range_x);
            for (int i = 0; i < lanes::kWidth<T>; ++i)
                if (out_of_range[i]) result[i] = std::sin(x[i]);
            return result;
        }
    }

    // r = |x| − k π/2 = s + c, quadrant = k mod 4.
    const T shifted = ax * kTwoOverPi + kRoundShift;
    const T k = shifted - kRoundShift;
    const lanes::Bits<T> quadrant = lanes::to_bits(shifted) & std::uint64_t{3};
    const T r1 = ax - k * kPiOver2Hi;  // exact
    const T p2 = k * kPiOver2Mid;      // exact
    const T s = r1 - p2;
    const T c = ((r1 - s) - p2) - k * kPiOver2Lo;  // (r1 − s) − p2 is exact (Fast2Sum)

    const auto cos_form = (quadrant & std::uint64_t{1}) != 0;
    const T z = s * s;
    const T z2 = z * z;
    const T half_z = 0.5 * z;
    const T w = 1.0 - half_z;
    T q[6];
    for (int i = 0; i < 6; ++i) q[i] = lanes::select<T>(cos_form, kSinCosPoly[1][i], kSinCosPoly[0][i]);
    const T poly = ((q[0] + q[1] * z) + z2 * (q[2] + q[3] * z)) + (z2 * z2) * (q[4] + q[5] * z);
    // sin(s + c) ≈ s + (c w + s z S(z)), with w ≈ cos s;
    // cos(s + c) ≈ w + ((((1 − w) − z/2) − s c) + z² C(z)), where (1 − w) − z/2 is exact.
    const T head = cos_form ? w : s;
    const T tail = cos_form ? ((1.0 - w) - half_z) - s * c : c * w;
    const T factor = cos_form ? z2 : s * z;
    // sin(r + k π/2) = sin r, cos r, −sin r, −cos r for k mod 4 = 0, 1, 2, 3.
    const T half_turn_sign = lanes::select<T>((quadrant & std::uint64_t{2}) != 0, -1.0, 1.0);
    const T sign = half_turn_sign * lanes::copysign(lanes::splat<T>(1.0), x);  // ±1, so exact
    const T result = sign * head + (sign * tail + (sign * factor) * poly);
    return ax < kSinTiny ? x : result;
}

}  // namespace isbs::elementary
