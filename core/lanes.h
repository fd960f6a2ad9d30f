#pragma once
// Numbers that are one double or W doubles in SIMD lanes, behind one vocabulary, so
// that the model laws, the elementary functions and the integrator are written once
// and run one landing at a time (double) or W landings at once (Vec<W>).
//
// A lane type is double or a GCC vector of W doubles. On both, +, −, ×, ÷,
// comparisons, `mask ? a : b`, !, && and || mean the same thing, applied lane by
// lane (a double operand is broadcast), and IEEE arithmetic rounds each lane
// exactly as it rounds a double, so every lane gets the bits the double path gets.
// What differs between the two is here: mask and bit-pattern types, broadcasting,
// lane access, sqrt, and "any lane".
//
// Vec<W> code must be compiled with the instruction set of its width (lane_kernel.cpp);
// code that only stores Vec<W> values (the batch driver) may be compiled for any x86-64.

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <immintrin.h>

namespace isbs::lanes {

template <int W>
struct VecOf {
    typedef double type __attribute__((vector_size(8 * W)));
    typedef std::int64_t mask __attribute__((vector_size(8 * W)));
    typedef std::uint64_t bits __attribute__((vector_size(8 * W)));
};

/// W doubles in SIMD lanes (W = 2: SSE2, 4: AVX2, 8: AVX-512).
template <int W>
using Vec = typename VecOf<W>::type;

template <class T>
struct Traits;

template <>
struct Traits<double> {
    static constexpr int width = 1;
    using Mask = bool;
    using Bits = std::uint64_t;
};

template <int W>
struct VecTraits {
    static constexpr int width = W;
    using Mask = typename VecOf<W>::mask;  ///< all ones (true) or all zeros per lane
    using Bits = typename VecOf<W>::bits;
};
template <>
struct Traits<Vec<2>> : VecTraits<2> {};
template <>
struct Traits<Vec<4>> : VecTraits<4> {};
template <>
struct Traits<Vec<8>> : VecTraits<8> {};

template <class T>
inline constexpr int kWidth = Traits<T>::width;
template <class T>
using Mask = typename Traits<T>::Mask;
template <class T>
using Bits = typename Traits<T>::Bits;

/// c in every lane.
template <class T>
inline T splat(double c) {
    if constexpr (std::is_same_v<T, double>) {
        return c;
    } else {
        T v;
        for (int i = 0; i < kWidth<T>; ++i) v[i] = c;
        return v;
    }
}

/// Lane i of v (v itself for a double).
template <class T>
inline double lane(const T& v, int i) {
    if constexpr (std::is_same_v<T, double>) {
        (void)i;
        return v;
    } else {
        return v[i];
    }
}

template <class T>
inline void set_lane(T& v, int i, double x) {
    if constexpr (std::is_same_v<T, double>) {
        (void)i;
        v = x;
    } else {
        v[i] = x;
    }
}

/// True if any lane of m is true (one sign-bit extraction per width).
template <class M>
inline bool any(const M& m) {
    if constexpr (std::is_same_v<M, bool>) {
        return m;
    } else if constexpr (sizeof(M) == 16) {
        return _mm_movemask_pd(reinterpret_cast<__m128d>(m)) != 0;
    } else if constexpr (sizeof(M) == 32) {
        return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) != 0;
    } else {
        const __m512i bits = reinterpret_cast<__m512i>(m);
        return _mm512_test_epi64_mask(bits, bits) != 0;
    }
}

/// True if every lane of m is true.
template <class M>
inline bool all(const M& m) {
    return !any(!m);
}

/// The bit pattern of each lane, and back.
template <class T>
inline Bits<T> to_bits(const T& x) {
    if constexpr (std::is_same_v<T, double>)
        return std::bit_cast<std::uint64_t>(x);
    else
        return reinterpret_cast<const Bits<T>&>(x);
}
template <class T>
inline T from_bits(const Bits<T>& b) {
    if constexpr (std::is_same_v<T, double>)
        return std::bit_cast<double>(b);
    else
        return reinterpret_cast<const T&>(b);
}

/// Correctly rounded square root (IEEE), so the same in every lane.
template <class T>
inline T sqrt(const T& x) {
    if constexpr (std::is_same_v<T, double>)
        return std::sqrt(x);
    else if constexpr (kWidth<T> == 2)
        return _mm_sqrt_pd(x);
    else if constexpr (kWidth<T> == 4)
        return _mm256_sqrt_pd(x);
    else
        return _mm512_maskz_sqrt_pd(0xFF, x);  // (the unmasked form warns in GCC 12's header)
}

inline constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;

/// |x|, by clearing the sign bit (exact, NaN stays NaN).
template <class T>
inline T abs(const T& x) {
    return from_bits<T>(to_bits(x) & ~kSignBit);
}

/// |magnitude| with the sign of `sign` (exact).
template <class T>
inline T copysign(const T& magnitude, const T& sign) {
    return from_bits<T>((to_bits(magnitude) & ~kSignBit) | (to_bits(sign) & kSignBit));
}

/// The lane type of a mixed expression: Vec<W> if either operand is one, else double.
template <class A, class B>
using Common = std::conditional_t<std::is_same_v<A, double>, B, A>;

/// x as a lane type T (a double is broadcast).
template <class T, class U>
inline T as(const U& x) {
    if constexpr (std::is_same_v<T, U>)
        return x;
    else
        return splat<T>(x);
}

/// In std::max / std::min / std::clamp order (a NaN first operand is returned):
/// max(a, b) = a < b ? b : a, min(a, b) = b < a ? b : a, clamp = lo if x < lo, hi if hi < x, else x.
template <class A, class B>
inline Common<A, B> max(const A& a, const B& b) {
    using T = Common<A, B>;
    const T ta = as<T>(a), tb = as<T>(b);
    return ta < tb ? tb : ta;
}
template <class A, class B>
inline Common<A, B> min(const A& a, const B& b) {
    using T = Common<A, B>;
    const T ta = as<T>(a), tb = as<T>(b);
    return tb < ta ? tb : ta;
}
template <class T, class L, class H>
inline T clamp(const T& x, const L& lo, const H& hi) {
    const T tl = as<T>(lo), th = as<T>(hi);
    return x < tl ? tl : (th < x ? th : x);
}

/// `mask ? a : b` where a or b may be a double (broadcast).
template <class T, class M, class A, class B>
inline T select(const M& mask, const A& a, const B& b) {
    return mask ? as<T>(a) : as<T>(b);
}

/// True where x is finite (x − x is 0 for finite x, NaN for ±∞ and NaN).
template <class T>
inline Mask<T> is_finite(const T& x) {
    return x - x == 0.0;
}

}  // namespace isbs::lanes
