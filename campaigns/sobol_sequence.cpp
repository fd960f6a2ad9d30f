#include "sobol_sequence.h"

#include <boost/random/sobol.hpp>

#include <stdexcept>
#include <string>

#include "random_stream.h"

namespace isbs {

namespace {

constexpr std::size_t max_sobol_dimensions = boost::random::default_sobol_table::max_dimension;

std::size_t checked_dimensions(std::size_t dimensions) {
    if (dimensions < 1 || dimensions > max_sobol_dimensions)
        throw std::invalid_argument("a Sobol' sequence has 1 to " + std::to_string(max_sobol_dimensions) +
                                    " dimensions, not " + std::to_string(dimensions));
    return dimensions;
}

}  // namespace

SobolSequence::SobolSequence(std::size_t dimensions)
    : directions_(digits * checked_dimensions(dimensions)), dimensions_(dimensions) {
    // Boost's engine starts at its sequence number n + 1 after seed(n) (it skips the
    // origin). The point whose Gray code is 2^(r−1) alone is v_{·,r}: sequence number
    // 2^r − 1, so seed(2^r − 2), then one coordinate per dimension.
    boost::random::sobol_engine<std::uint64_t, digits> engine(dimensions);
    for (unsigned digit = 1; digit <= digits; ++digit) {
        const std::uint64_t sequence_number = digit == digits ? ~std::uint64_t{0} : (std::uint64_t{1} << digit) - 1;
        engine.seed(sequence_number - 1);
        for (std::size_t j = 0; j < dimensions; ++j) directions_[index(j, digit)] = engine();
    }
}

std::uint64_t SobolSequence::coordinate(std::uint64_t k, std::size_t dimension) const {
    std::uint64_t x = 0;
    unsigned digit = 1;
    for (std::uint64_t gray = k ^ (k >> 1); gray != 0; gray >>= 1, ++digit)
        if (gray & 1) x ^= directions_[index(dimension, digit)];
    return x;
}

ScrambledSobol::ScrambledSobol(std::uint64_t seed, std::uint64_t stream, std::size_t dimensions)
    : SobolSequence(dimensions), shifts_(dimensions) {
    for (std::size_t j = 0; j < dimensions; ++j) {
        RandomStream bits(seed, stream, j);
        shifts_[j] = bits.next_word();
        // Column s of M_j: input digit s (bit 64 − s) maps to itself and to random
        // less significant output digits (lower-triangular, unit diagonal).
        std::uint64_t columns[digits];
        for (unsigned s = 1; s <= digits; ++s) {
            const std::uint64_t own_bit = std::uint64_t{1} << (digits - s);
            columns[s - 1] = own_bit | (bits.next_word() & (own_bit - 1));
        }
        for (unsigned r = 1; r <= digits; ++r) {
            const std::uint64_t v = directions_[index(j, r)];
            std::uint64_t scrambled = 0;
            for (unsigned s = 1; s <= digits; ++s)
                if ((v >> (digits - s)) & 1) scrambled ^= columns[s - 1];
            directions_[index(j, r)] = scrambled;
        }
    }
}

void ScrambledSobol::point(std::uint64_t k, std::span<double> out) const {
    if (out.size() != dimensions())
        throw std::invalid_argument("a Sobol' point has " + std::to_string(dimensions()) + " coordinates");
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = open_unit_interval(coordinate(k, j) ^ shifts_[j]);
}

}  // namespace isbs
