// campaigns/sobol_sequence.h and latin_hypercube.h: the unscrambled Sobol' points are
// those of the published Joe–Kuo direction numbers, the scrambled ones keep the net
// structure and are unbiased, and a Latin hypercube has one point per stratum in
// every marginal.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "latin_hypercube.h"
#include "quantiles.h"
#include "random_stream.h"
#include "sobol_sequence.h"

namespace {

/// Direction number v_r · 2^64 from the initial m_1..m_s of one line of
/// new-joe-kuo-6.21201 (dimension ≥ 2: degree s, coefficients a) by the recurrence
///   m_r = 2 a_1 m_{r−1} ⊕ 4 a_2 m_{r−2} ⊕ … ⊕ 2^{s−1} a_{s−1} m_{r−s+1} ⊕ 2^s m_{r−s} ⊕ m_{r−s},
/// v_r = m_r / 2^r (Bratley & Fox 1988; Joe & Kuo 2008), written independently of Boost.
std::vector<std::uint64_t> joe_kuo_directions(unsigned s, unsigned a, std::vector<std::uint64_t> m, unsigned digits) {
    for (unsigned r = s; r < digits; ++r) {
        std::uint64_t next = m[r - s] ^ (m[r - s] << s);
        for (unsigned k = 1; k < s; ++k)
            if ((a >> (s - 1 - k)) & 1) next ^= m[r - k] << k;
        m.push_back(next);
    }
    std::vector<std::uint64_t> v(digits);
    for (unsigned r = 0; r < digits; ++r) v[r] = m[r] << (63 - r);
    return v;
}

}  // namespace

TEST_CASE("The unscrambled Sobol' points are the Joe–Kuo direction numbers' points in Gray-code order") {
    // The first 8 points of dimensions 1–3, by hand from m = (1, 1, 1), (1, 3, 5) and
    // (1, 3, 3): dimension 1 has v_r = 2^-r, dimension 2 (s = 1, a = 0) m = 1, 3, 5,
    // dimension 3 (s = 2, a = 1) m = 1, 3, 3.
    const std::array<std::array<double, 3>, 8> published{{{0, 0, 0},
                                                          {0.5, 0.5, 0.5},
                                                          {0.75, 0.25, 0.25},
                                                          {0.25, 0.75, 0.75},
                                                          {0.375, 0.375, 0.625},
                                                          {0.875, 0.875, 0.125},
                                                          {0.625, 0.125, 0.875},
                                                          {0.125, 0.625, 0.375}}};
    const isbs::SobolSequence sequence(7);
    for (std::size_t k = 0; k < published.size(); ++k)
        for (std::size_t j = 0; j < 3; ++j)
            CHECK(static_cast<double>(sequence.coordinate(k, j)) * 0x1p-64 == published[k][j]);

    // Dimensions 2–7 (lines "2 1 0 1" … "7 4 4 1 3 5 13" of new-joe-kuo-6.21201), all 64 digits.
    struct Line {
        unsigned s, a;
        std::vector<std::uint64_t> m;
    };
    const std::vector<Line> lines{{1, 0, {1}},       {2, 1, {1, 3}},       {3, 1, {1, 3, 1}},
                                  {3, 2, {1, 1, 1}}, {4, 1, {1, 1, 3, 3}}, {4, 4, {1, 3, 5, 13}}};
    for (std::size_t line = 0; line < lines.size(); ++line) {
        const auto v = joe_kuo_directions(lines[line].s, lines[line].a, lines[line].m, 64);
        for (unsigned r = 1; r <= 64; ++r) CHECK(sequence.direction(line + 1, r) == v[r - 1]);
        for (std::uint64_t k = 0; k < 1024; ++k) {
            std::uint64_t x = 0;
            for (unsigned r = 0; r < 64; ++r)
                if (((k ^ (k >> 1)) >> r) & 1) x ^= v[r];
            REQUIRE(sequence.coordinate(k, line + 1) == x);
        }
    }
    for (unsigned r = 1; r <= 64; ++r) CHECK(sequence.direction(0, r) == std::uint64_t{1} << (64 - r));
}

TEST_CASE("A scrambled Sobol' design keeps one point per elementary interval and is unbiased") {
    constexpr unsigned m = 10;
    constexpr std::uint64_t n = std::uint64_t{1} << m;
    const isbs::ScrambledSobol design(2024, isbs::stream_id("test:sobol"), 5);
    std::vector<std::vector<double>> points(n, std::vector<double>(5));
    for (std::uint64_t k = 0; k < n; ++k) design.point(k, points[k]);
    // Every one-dimensional projection of the first 2^m points: one point per interval of width 2^-m.
    for (std::size_t j = 0; j < 5; ++j) {
        std::vector<int> per_stratum(n, 0);
        for (const auto& p : points) {
            REQUIRE(p[j] > 0.0);
            REQUIRE(p[j] < 1.0);
            ++per_stratum[static_cast<std::size_t>(p[j] * static_cast<double>(n))];
        }
        CHECK(std::count(per_stratum.begin(), per_stratum.end(), 1) == static_cast<long>(n));
    }
    // Dimensions 1 and 2 form a (0, m, 2)-net: one point in each 2^-5 × 2^-5 box.
    std::vector<int> per_box(n, 0);
    for (const auto& p : points) ++per_box[static_cast<std::size_t>(p[0] * 32) * 32 + static_cast<std::size_t>(p[1] * 32)];
    CHECK(std::count(per_box.begin(), per_box.end(), 1) == static_cast<long>(n));

    // Unbiased: R = 64 scrambles estimate ∫ Π_j 2 x_j dx = 1 (5 dimensions, 256 points
    // each); their mean lies within 4 standard errors of 1, and two seeds differ.
    std::vector<double> estimates;
    for (std::uint64_t seed = 0; seed < 64; ++seed) {
        const isbs::ScrambledSobol replicate(seed, isbs::stream_id("test:sobol"), 5);
        std::vector<double> x(5);
        double sum = 0.0;
        for (std::uint64_t k = 0; k < 256; ++k) {
            replicate.point(k, x);
            double f = 1.0;
            for (double xj : x) f *= 2.0 * xj;
            sum += f;
        }
        estimates.push_back(sum / 256.0);
    }
    const auto moments = isbs::moments_in_order(estimates);
    CHECK(moments.sd > 0.0);
    CHECK(std::abs(moments.mean - 1.0) < 4.0 * moments.sd / std::sqrt(64.0));
}

TEST_CASE("A Latin hypercube has one point per stratum in every marginal and is a function of its seed") {
    for (long n : {1L, 7L, 1000L}) {
        const isbs::LatinHypercube design(99, isbs::stream_id("test:lhs"), n, 4);
        std::vector<std::vector<int>> per_stratum(4, std::vector<int>(static_cast<std::size_t>(n), 0));
        std::vector<double> x(4);
        for (long k = 0; k < n; ++k) {
            design.point(k, x);
            for (std::size_t j = 0; j < 4; ++j) {
                REQUIRE(x[j] > 0.0);
                REQUIRE(x[j] < 1.0);
                ++per_stratum[j][static_cast<std::size_t>(x[j] * static_cast<double>(n))];
            }
        }
        for (const auto& counts : per_stratum) CHECK(std::count(counts.begin(), counts.end(), 1) == n);
    }
    const isbs::LatinHypercube a(1, 5, 100, 3), b(1, 5, 100, 3), c(2, 5, 100, 3);
    std::vector<double> xa(3), xb(3), xc(3);
    a.point(42, xa);
    b.point(42, xb);
    c.point(42, xc);
    CHECK(xa == xb);
    CHECK(xa != xc);
    CHECK_THROWS_AS(a.point(100, xa), std::invalid_argument);
}
