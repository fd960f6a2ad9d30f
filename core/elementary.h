#pragma once
// Portable, deterministic atan and sin for the tyre magic formula (tyre.h).
//
// Only +, −, ×, ÷, comparisons, integer and sign-bit operations (std::fabs,
// std::copysign) on IEEE doubles in a fixed order, round-to-nearest: the same
// bits on every x86-64 machine as long as no FMA contraction is allowed
// (-ffp-contract=off, no -ffast-math). No data-dependent branches besides
// sin's range checks, so the latency does not depend on branch prediction.
//
// Coefficients: weighted Remez minimax fits of the relative error (mpmath,
// 256-bit), rounded to double; the error figures are those of the rounded
// coefficients. Tables: exact doubles c and atan(c) rounded to hi + lo.
// Accuracy against long-double atanl / sinl: tests/test_elementary.cpp.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace isbs::elementary {

namespace detail {

/// A reduction centre c of atan and atan(c) = hi + lo (to ~107 bits).
struct AtanCentre {
    double c, atan_hi, atan_lo;
};

/// [0]: c = 0, for t < 2^-5. [1 + 8 i + j]: t in [2^(i−5) (1 + j/8), 2^(i−5) (1 + (j+1)/8)),
/// i.e. indexed by t's exponent and top three mantissa bits, c = the double nearest
/// tan of the bin's middle angle (|u| ≤ 0.0294). [81]: c = 2^600, for t ≥ 2^5, where
/// (t − c)/(1 + t c) is −1/t to a few ulps and atan(c) is π/2 to double-double precision.
inline constexpr AtanCentre kAtanCentres[82] = {
    {0x0.0p+0, 0x0.0p+0, 0x0.0p+0},
    {0x1.0fffbc133c889p-5, 0x1.0fe629d01bfd5p-5, -0x1.05b0489e5e065p-59},
    {0x1.2fffb41ad47d3p-5, 0x1.2fdc026cc4738p-5, 0x1.411a8d2da645cp-65},
    {0x1.4fffac2432574p-5, 0x1.4fcf7cbb20283p-5, 0x1.319afc69607bcp-61},
    {0x1.6fffa42f855bap-5, 0x1.6fc0595158aabp-5, 0x1.651d46669c513p-59},
    {0x1.8fff9c3cfca86p-5, 0x1.8fae58e4d2f85p-5, -0x1.3a6123ad7626bp-61},
    {0x1.afff944cc730ep-5, 0x1.af993c4d1a491p-5, 0x1.481d067c5daa8p-59},
    {0x1.cfff8c5f13baap-5, 0x1.cf80c486c6e63p-5, -0x1.479c6c111b5a0p-64},
    {0x1.efff847410d95p-5, 0x1.ef64b2b660b36p-5, 0x1.b6f3e731a4ef3p-60},
    {0x1.0ffef132c34e6p-4, 0x1.0f98dcd4f5627p-4, -0x1.8c7cc4aabd29fp-58},
    {0x1.2ffed1ab81d27p-4, 0x1.2f70666c2417bp-4, 0x1.bcf86ce84c2fbp-59},
    {0x1.4ffeb2403adf4p-4, 0x1.4f3e8af2796a8p-4, -0x1.ac23777ee9799p-58},
    {0x1.6ffe92f3c06f5p-4, 0x1.6f0253aeae460p-4, 0x1.c43632b38e878p-58},
    {0x1.8ffe73c8db1a1p-4, 0x1.8ebacbce96700p-4, 0x1.fdda6bafeeda0p-61},
    {0x1.affe54c24947dp-4, 0x1.ae670091f725bp-4, -0x1.97a49bdbd3878p-58},
    {0x1.cffe35e2be6bdp-4, 0x1.ce0601746e119p-4, 0x1.57512200a1159p-61},
    {0x1.effe172ce2454p-4, 0x1.ed96e056574eep-4, -0x1.8ce15bf183c42p-60},
    {0x1.0ffbd2ebf8a30p-3, 0x1.0e66c242d276fp-3, 0x1.70296b7af1bafp-57},
    {0x1.2ffb5a48eced3p-3, 0x1.2dc74f1e54ccap-3, -0x1.b58b7c9d77797p-59},
    {0x1.4ffae34da6868p-3, 0x1.4d0380382926cp-3, -0x1.c29ae0aaaa16cp-57},
    {0x1.6ffa6e1f59fcep-3, 0x1.6c17e35068eb6p-3, 0x1.30790b37eaac0p-57},
    {0x1.8ff9fae132c6bp-3, 0x1.8b0121a9d7094p-3, 0x1.b3f50a6cc0f02p-58},
    {0x1.aff989b436929p-3, 0x1.a9bc01dff7364p-3, -0x1.1d242e64fc863p-59},
    {0x1.cff91ab72d56fp-3, 0x1.c845698d95bedp-3, -0x1.c662df8e7e4f2p-57},
    {0x1.eff8ae068e2d4p-3, 0x1.e69a5ec266c0ap-3, -0x1.ef38eb099039fp-59},
    {0x1.0ff01fb0dd682p-2, 0x1.09cd84fd118f3p-2, 0x1.90991a179f493p-58},
    {0x1.2fee8ae31030cp-2, 0x1.277366d09eea2p-2, 0x1.25d3d7b856484p-56},
    {0x1.4fed0b845e31ap-2, 0x1.44992682cdc8bp-2, -0x1.de551d8051f36p-57},
    {0x1.6feba2754eed0p-2, 0x1.613636d9b561dp-2, -0x1.153e70a08c7eep-58},
    {0x1.8fea504c658d6p-2, 0x1.7d4333d977d0bp-2, 0x1.04893b171454fp-57},
    {0x1.afe9155a60e3dp-2, 0x1.98b9dfe8b1f91p-2, 0x1.78f64e327a000p-56},
    {0x1.cfe7f1afb3c0bp-2, 0x1.b3951c68d76f6p-2, 0x1.2b6a173895461p-57},
    {0x1.efe6e522ddb0ap-2, 0x1.cdd0de75842a0p-2, -0x1.4702fcc52ac12p-56},
    {0x1.0fcaffad41c5cp-1, 0x1.f3bb2178c0e78p-2, -0x1.b8d9e6a4c823bp-57},
    {0x1.2fc7d6e114e39p-1, 0x1.122c5205d17c2p-1, 0x1.8488b123a995cp-56},
    {0x1.4fc5506322064p-1, 0x1.292fde4569b38p-1, -0x1.9728264545143p-56},
    {0x1.6fc35d2260530p-1, 0x1.3eebfdffa6b4ep-1, 0x1.26bf3fe0c4da1p-56},
    {0x1.8fc1ecd5fda0ep-1, 0x1.5368c951e9cfdp-1, -0x1.63a231d286331p-55},
    {0x1.afc0ef09aa1bap-1, 0x1.66b18a64770a6p-1, -0x1.c0f6776132574p-56},
    {0x1.cfc053dd66bc6p-1, 0x1.78d3c3e46e840p-1, 0x1.dae5b53a134f4p-57},
    {0x1.efc00c8276becp-1, 0x1.89de605acdbb2p-1, 0x1.fbabd5d413e8ap-55},
    {0x1.0f805851727aep+0, 0x1.a12a5465464d0p-1, 0x1.6d26e6c914d44p-56},
    {0x1.2f81f3b27b4ffp+0, 0x1.bd7e5c7f48613p-1, 0x1.263dd5fcf7eeap-55},
    {0x1.4f84a7fa232a8p+0, 0x1.d68acce2662b8p-1, 0x1.593eaf8d0abdcp-56},
    {0x1.6f880a28efe83p+0, 0x1.ecbf48ba52636p-1, 0x1.621fe8d79783fp-56},
    {0x1.8f8bce8a6bfecp+0, 0x1.003f6885d7e92p+0, 0x1.2b397e3736185p-54},
    {0x1.af8fc0e52f4b4p+0, 0x1.090fb29ead13bp+0, -0x1.c54ca90b83a6ep-55},
    {0x1.cf93be060ecaep+0, 0x1.10f56812a56c0p+0, -0x1.3ecdb500efbe1p-55},
    {0x1.ef97aecb72d5dp+0, 0x1.180ffb4726593p+0, -0x1.6bdf046e36a46p-54},
    {0x1.0f3ad7fd184d5p+1, 0x1.213e874487c35p+0, -0x1.d5ad5eab35c12p-54},
    {0x1.2f48f31f37593p+1, 0x1.2be2e6787c3e6p+0, 0x1.feaa9a220949ap-54},
    {0x1.4f55b6cef441ep+1, 0x1.34c6bf325c07ep+0, -0x1.96488224feef5p-54},
    {0x1.6f61298429906p+1, 0x1.3c4c0ec2ddc59p+0, 0x1.6b9e31d9c007fp-54},
    {0x1.8f6b661c59aa5p+1, 0x1.42bb5f776eb80p+0, 0x1.33195e6c1b773p-56},
    {0x1.af748dce6ab2ap+1, 0x1.484b2bfec6da2p+0, 0x1.d5e63ceeb676dp-54},
    {0x1.cf7cc1d9a7a2cp+1, 0x1.4d24f736657dep+0, 0x1.bb53c436fb2d7p-56},
    {0x1.ef8420e73ad6bp+1, 0x1.5168d3fc2e18ap+0, 0x1.1adb0322cf871p-57},
    {0x1.0f1bbcdcbfa54p+2, 0x1.56c6e7397f5aep+0, 0x1.807de4eff0a3dp-54},
    {0x1.2f3197f54f7b2p+2, 0x1.5cde1b39b4b5bp+0, 0x1.aa0bca7d8a5bdp-54},
    {0x1.4f43cbae71533p+2, 0x1.61d602c974a69p+0, 0x1.800a1bf3d764ep-55},
    {0x1.6f53268e81c52p+2, 0x1.65f6ad3e2f31cp+0, 0x1.15d16b635cccap-55},
    {0x1.8f60417ebb26bp+2, 0x1.69721a5f6ad16p+0, 0x1.bb34f0a20b319p-56},
    {0x1.af6b8f0381701p+2, 0x1.6c6c031f31336p+0, 0x1.393e4267af6e7p-55},
    {0x1.cf756609ead4ep+2, 0x1.6efe93a7acbcap+0, -0x1.bd55c5e624d1ap-55},
    {0x1.ef7e09779766cp+2, 0x1.713d651eccddcp+0, 0x1.3ec372f286d0dp-55},
    {0x1.0f125bf6adb33p+3, 0x1.740ad3e9ebafbp+0, 0x1.737af432c7812p-54},
    {0x1.2f2aca3c2a20fp+3, 0x1.7733bff5d0614p+0, 0x1.a5f77ff44d836p-54},
    {0x1.4f3eb5a3d3cc2p+3, 0x1.79c305c186612p+0, 0x1.af430729c1e64p-54},
    {0x1.6f4f4084a8e7dp+3, 0x1.7be097cf034c3p+0, -0x1.dea293904f50dp-56},
    {0x1.8f5d341c43ed9p+3, 0x1.7da7acc32d998p+0, -0x1.012c68f073537p-58},
    {0x1.af692011d500cp+3, 0x1.7f2b719886c0ep+0, -0x1.4f6597191a065p-55},
    {0x1.cf736d91e3d46p+3, 0x1.8079ccaa77e23p+0, 0x1.bfcf998159ee5p-63},
    {0x1.ef7c6b51e9790p+3, 0x1.819d101b47f67p+0, 0x1.f74f363b6f71fp-54},
    {0x1.0f0fe47c31818p+4, 0x1.8307cb21f6a4ep+0, -0x1.55b36d8b57be5p-54},
    {0x1.2f2904aa0afb5p+4, 0x1.84a018a9dd3c9p+0, -0x1.e68c13e260a87p-55},
    {0x1.4f3d6508ab449p+4, 0x1.85ea3dc8924acp+0, -0x1.a5f6289991065p-54},
    {0x1.6f4e3febb8e63p+4, 0x1.86fabbe8ca352p+0, -0x1.a991a26ec2a45p-54},
    {0x1.8f5c6c1195cffp+4, 0x1.87df7a2d21048p+0, 0x1.955c588036116p-55},
    {0x1.af68811ffb82fp+4, 0x1.88a23b9613a80p+0, 0x1.a7480a8bd4873p-54},
    {0x1.cf72ed335d6f4p+4, 0x1.894a0ea1c01cep+0, -0x1.1d25a5ab0a922p-56},
    {0x1.ef7c022a5aceap+4, 0x1.89dc2dc705080p+0, 0x1.ccd508a1aa57cp-58},
    {0x1.0000000000000p+600, 0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
};
/// Biased exponent · 8 + top three mantissa bits of 2^-5, minus one (the bin of kAtanCentres[1]).
inline constexpr std::int64_t kAtanBinOffset = ((1023 - 5) << 3) - 1;
inline constexpr std::int64_t kAtanLastBin = 81;

/// atan(u) ≈ u + u z P(z), z = u², |u| ≤ 1/32: relative error < 2^-62.
inline constexpr double kAtanPoly[4] = {-0x1.55555555554edp-2, 0x1.99999997a1250p-3, -0x1.2492315754617p-3,
                                        0x1.c639c8cf26d9bp-4};

/// Fast-path bound of sin: k = round(|x| 2/π) ≤ 652 < 2^10.
inline constexpr double kSinMaxArgument = 1024.0;
/// Below this sin x = x (1 − x²/6 + …) rounds to x.
inline constexpr double kSinTiny = 0x1p-26;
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
/// sin(x + k π/2) has the sign of sin x for k mod 4 in {0, 1}, the opposite for {2, 3}.
inline constexpr double kHalfTurnSign[2] = {1.0, -1.0};

}  // namespace detail

/// Arctangent of any double, error < 1 ulp; atan(±0) = ±0, atan(±∞) = ±π/2
/// (rounded), NaN → NaN, atan(−x) = −atan(x) exactly.
///
/// Method: with t = |x| and a centre c from a table indexed by t's leading bits,
/// atan(t) = atan(c) + atan(u), u = (t − c)/(1 + t c) (t − c exact), |u| ≤ 1/32;
/// atan(u) by a degree-9 odd minimax polynomial; atan(c) added in two parts.
inline double atan(double x) {
    using namespace detail;
    const double t = std::fabs(x);
    const std::int64_t bin = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(t) >> 49) - kAtanBinOffset;
    const AtanCentre& g = kAtanCentres[static_cast<std::size_t>(std::clamp<std::int64_t>(bin, 0, kAtanLastBin))];
    constexpr double kMax = std::numeric_limits<double>::max();
    const double t_finite = kMax < t ? kMax : t;  // t = ∞ would give ∞/∞; NaN stays NaN
    const double u = (t_finite - g.c) / (1.0 + t_finite * g.c);

    const double head = g.atan_hi + u;               // Fast2Sum: |atan_hi| ≥ |u| or atan_hi = 0,
    const double head_err = (g.atan_hi - head) + u;  // so head + head_err = atan_hi + u exactly
    const double z = u * u;
    const double* p = kAtanPoly;
    const double poly = (p[0] + p[1] * z) + (z * z) * (p[2] + p[3] * z);
    return std::copysign(head + ((head_err + g.atan_lo) + (u * z) * poly), x);
}

/// Sine, error < 1 ulp for |x| ≤ 1024 (the fast path), with sin(±0) = ±0 and
/// sin(−x) = −sin(x) exactly. For |x| > 1024, ±∞ and NaN it returns std::sin(x)
/// (accurate, but not bit-reproducible across C libraries).
///
/// Method: Cody–Waite reduction r = |x| − k π/2 with π/2 in three parts, the
/// first two products exact, giving r = s + c to better than 2^-126 absolute
/// (|r| ≥ 2^-60.5 for every double x ≠ 0 in range). Then sin r or cos r by
/// k mod 4, from degree-13/14 minimax polynomials sharing one evaluation
/// (coefficients chosen by k's parity).
inline double sin(double x) {
    using namespace detail;
    const double ax = std::fabs(x);
    if (!(ax <= kSinMaxArgument)) return std::sin(x);
    if (ax < kSinTiny) return x;

    const double shifted = ax * kTwoOverPi + kRoundShift;
    const double k = shifted - kRoundShift;
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3;  // k mod 4
    const double r1 = ax - k * kPiOver2Hi;  // exact
    const double p2 = k * kPiOver2Mid;      // exact
    const double s = r1 - p2;
    const double c = ((r1 - s) - p2) - k * kPiOver2Lo;  // (r1 − s) − p2 is exact

    const double z = s * s;
    const double z2 = z * z;
    const double half_z = 0.5 * z;
    const double w = 1.0 - half_z;
    const std::size_t odd = quadrant & 1;
    const double* q = kSinCosPoly[odd];
    const double poly = ((q[0] + q[1] * z) + z2 * (q[2] + q[3] * z)) + (z2 * z2) * (q[4] + q[5] * z);
    // Even k: sin(s + c) ≈ s + (c w + s z S(z)), with cos s ≈ w.
    // Odd k:  cos(s + c) ≈ w + (((1 − w) − z/2 − s c) + z² C(z)), with (1 − w) − z/2 exact.
    // Selected through arrays rather than branches; ±1 factors keep everything exact.
    const double sign = kHalfTurnSign[quadrant >> 1] * std::copysign(1.0, x);
    const double head[2] = {s, w};
    const double tail[2] = {c * w, ((1.0 - w) - half_z) - s * c};
    const double factor[2] = {s * z, z2};
    return sign * head[odd] + (sign * tail[odd] + (sign * factor[odd]) * poly);
}

}  // namespace isbs::elementary
