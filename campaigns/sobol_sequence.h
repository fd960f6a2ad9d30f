#pragma once
// The Sobol' low-discrepancy sequence and its seeded randomisation, a design for
// quasi-Monte Carlo campaigns (design = "sobol").
//
// Sequence: the direction numbers of Joe & Kuo (new-joe-kuo-6.21201, up to 3667
// dimensions) as shipped by Boost.Random (boost::random::sobol). Point k, k = 0, 1, …,
// in Gray-code order, as 64-digit binary fractions x = Σ_r x_r 2^-r:
//     x_j(k) = ⊕_{r : bit r of g(k) is 1} v_{j,r},   g(k) = k ⊕ (k >> 1),
// v_{j,r} the r-th direction number of dimension j. Point 0 is the origin and is kept
// (Owen 2020, "On dropping the first Sobol' point"): the first 2^m points are then a
// (t, m, d)-net, in particular every one-dimensional projection has one point in each
// of the 2^m intervals [i 2^-m, (i + 1) 2^-m).
//
// Randomisation: Matoušek's random linear matrix scramble followed by a random digital
// shift (Matoušek 1998; Owen 2003 "Variance with alternative scramblings"):
//     y_j = M_j x_j ⊕ e_j   over GF(2), digit by digit,
// M_j a random lower-triangular 64 × 64 binary matrix with unit diagonal (output digit
// r depends on input digits 1..r), e_j a random 64-digit shift. M_j is invertible and
// lower-triangular, so the net property is kept; the shift makes every point uniform
// on [0, 1)^d, so an average over the points is an unbiased estimate and R independent
// randomisations give a t-interval. Being linear, the scramble is applied once to the
// direction numbers (v'_{j,r} = M_j v_{j,r}), and a point costs one XOR per set bit
// of g(k) and coordinate. The random bits of dimension j are word 0..64 of the stream
// (seed, stream, j) (random_stream.h): the design is a pure function of the seed.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace isbs {

/// The unscrambled sequence: coordinates as 64-bit binary fractions (x_j(k) · 2^64).
class SobolSequence {
public:
    /// Throws std::invalid_argument unless 1 ≤ dimensions ≤ 3667.
    explicit SobolSequence(std::size_t dimensions);

    std::size_t dimensions() const noexcept { return dimensions_; }

    /// Coordinate j of point k (Gray-code order, point 0 the origin).
    std::uint64_t coordinate(std::uint64_t k, std::size_t dimension) const;

    /// The direction number v_{j,r} · 2^64, r = 1..64.
    std::uint64_t direction(std::size_t dimension, unsigned digit) const { return directions_[index(dimension, digit)]; }

protected:
    static constexpr unsigned digits = 64;
    /// Where v_{j,r} (r = 1..64, the most significant digit first) is in directions_.
    std::size_t index(std::size_t dimension, unsigned digit) const { return (digit - 1) * dimensions_ + dimension; }

    std::vector<std::uint64_t> directions_;  ///< v_{j,r} · 2^64 at index(j, r)

private:
    std::size_t dimensions_;
};

/// The scrambled sequence of one seed and stream: points strictly inside (0, 1)^d.
class ScrambledSobol : private SobolSequence {
public:
    /// Throws std::invalid_argument unless 1 ≤ dimensions ≤ 3667.
    ScrambledSobol(std::uint64_t seed, std::uint64_t stream, std::size_t dimensions);

    using SobolSequence::dimensions;

    /// Point k: open_unit_interval(M_j x_j(k) ⊕ e_j) for each j (random_stream.h);
    /// throws std::invalid_argument unless out.size() == dimensions().
    void point(std::uint64_t k, std::span<double> out) const;

private:
    std::vector<std::uint64_t> shifts_;  ///< e_j
};

}  // namespace isbs
