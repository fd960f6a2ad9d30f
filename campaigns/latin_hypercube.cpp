#include "latin_hypercube.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "random_stream.h"

namespace isbs {

LatinHypercube::LatinHypercube(std::uint64_t seed, std::uint64_t stream, long points, std::size_t dimensions)
    : seed_(seed), jitter_stream_(stream + 1), points_(points), dimensions_(dimensions) {
    if (points < 1 || dimensions < 1)
        throw std::invalid_argument("a Latin hypercube needs at least one point and one dimension");
    strata_.resize(static_cast<std::size_t>(points) * dimensions);
    for (std::size_t j = 0; j < dimensions; ++j) {
        const auto first = strata_.begin() + static_cast<std::ptrdiff_t>(j * static_cast<std::size_t>(points));
        std::iota(first, first + points, 0L);
        // Fisher–Yates: position i swaps with a uniform position in [0, i].
        RandomStream shuffle(seed, stream, j);
        for (long i = points - 1; i > 0; --i) {
            const auto other = static_cast<long>(shuffle.uniform() * static_cast<double>(i + 1));
            std::swap(first[i], first[other]);
        }
    }
}

void LatinHypercube::point(long k, std::span<double> out) const {
    if (k < 0 || k >= points_ || out.size() != dimensions_)
        throw std::invalid_argument("Latin hypercube point " + std::to_string(k) + " of " + std::to_string(points_) +
                                    " with " + std::to_string(out.size()) + " coordinates (expected " +
                                    std::to_string(dimensions_) + ")");
    RandomStream jitter(seed_, jitter_stream_, static_cast<std::uint64_t>(k));
    const double n = static_cast<double>(points_);
    for (std::size_t j = 0; j < dimensions_; ++j) {
        const long stratum = strata_[j * static_cast<std::size_t>(points_) + static_cast<std::size_t>(k)];
        // i + u can round up to i + 1: keep the point below the stratum's upper edge.
        const double upper_edge = static_cast<double>(stratum + 1) / n;
        out[j] = std::min((static_cast<double>(stratum) + jitter.uniform()) / n, std::nextafter(upper_edge, 0.0));
    }
}

}  // namespace isbs
