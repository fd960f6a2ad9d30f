#pragma once
// Latin hypercube design (McKay, Beckman & Conover 1979) for design = "lhs": n points
// in (0, 1)^d whose every one-dimensional projection has exactly one point in each of
// the n strata [i/n, (i + 1)/n):
//     x_j(k) = (π_j(k) + u_j(k)) / n,
// π_j a uniformly random permutation of 0..n−1 per dimension (Fisher–Yates on the
// stream (seed, stream, j)), u_j(k) uniform in (0, 1) (word j of the stream
// (seed, stream + 1, k)), lowered to the largest double below (π_j(k) + 1)/n when the
// rounding of π_j(k) + u_j(k) reaches it. Each point is uniform on (0, 1)^d, so averages over the
// design are unbiased; R independent designs (seeds) give a t-interval. The design
// is a pure function of (seed, stream, n, d), whatever the thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace isbs {

class LatinHypercube {
public:
    /// Throws std::invalid_argument unless points ≥ 1 and dimensions ≥ 1.
    LatinHypercube(std::uint64_t seed, std::uint64_t stream, long points, std::size_t dimensions);

    long points() const noexcept { return points_; }
    std::size_t dimensions() const noexcept { return dimensions_; }

    /// Point k, 0 ≤ k < points(), into `out` (size dimensions()), strictly inside (0, 1);
    /// throws std::invalid_argument otherwise.
    void point(long k, std::span<double> out) const;

private:
    std::uint64_t seed_;
    std::uint64_t jitter_stream_;
    long points_;
    std::size_t dimensions_;
    std::vector<long> strata_;  ///< π_j(k) at j · points + k
};

}  // namespace isbs
