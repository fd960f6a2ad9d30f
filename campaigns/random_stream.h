#pragma once
// Counter-based random streams for Monte Carlo campaigns. A run's random inputs
// are a pure function of (campaign seed, stream id, run index): no state is
// shared between runs or threads, so results are bit-identical on any machine
// and any thread count.
//
// Reproducibility contract (changing any of this changes every campaign):
//   stream_id(name)  FNV-1a 64 of the name's bytes.
//   word k of the stream (seed, stream, run_index), k = 0, 1, 2, ...:
//       word k mod 4 of Philox4x64-10(key {seed, stream}, counter {run_index, k div 4, 0, 0})
//   uniform() of word w:  ((w >> 12) + 1/2) · 2^-52
//       the midpoint of one of 2^52 equal cells of [0, 1), built from the top 52 bits.
//
// Why 52 bits and not 53: the midpoint (k + 1/2) · 2^-53 of a 53-bit cell needs 54
// significant bits once k >= 2^52, so in double it rounds (ties to even) and the
// top cell rounds to exactly 1.0. (2k + 1) · 2^-53 with k < 2^52 is always exact,
// so every uniform() lies in [2^-53, 1 - 2^-53] and u and 1 - u are equally likely.

#include <Random123/philox.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "text.h"

namespace isbs {

/// FNV-1a 64 of the bytes of `name` (text.h).
constexpr std::uint64_t stream_id(std::string_view name) noexcept { return fnv1a(name); }

/// ((word >> 12) + 1/2) · 2^-52, exact in double and strictly inside (0, 1).
constexpr double open_unit_interval(std::uint64_t word) noexcept {
    return static_cast<double>(word >> 12) * 0x1p-52 + 0x1p-53;
}

/// The random words of one (seed, stream, run) in order; see the contract above.
/// Holds the key, the counter and one block of four words: cheap to construct, no heap.
class RandomStream {
public:
    RandomStream(std::uint64_t seed, std::uint64_t stream, std::uint64_t run_index) noexcept
        : key_{{seed, stream}}, counter_{{run_index, 0, 0, 0}} {}

    /// Word k of the stream: word k mod 4 of Philox4x64-10({seed, stream}, {run_index, k div 4, 0, 0}).
    std::uint64_t next_word() noexcept {
        if (used_words_ == words_per_block) {
            block_ = r123::Philox4x64{}(counter_, key_);
            ++counter_[1];
            used_words_ = 0;
        }
        return block_[used_words_++];
    }

    /// open_unit_interval(next_word()): a double in [2^-53, 1 - 2^-53].
    double uniform() noexcept { return open_unit_interval(next_word()); }

private:
    static constexpr std::size_t words_per_block = 4;

    r123::Philox4x64::key_type key_;      ///< {seed, stream}
    r123::Philox4x64::ctr_type counter_;  ///< {run_index, the next block to draw, 0, 0}
    r123::Philox4x64::ctr_type block_{};  ///< the block being handed out
    std::size_t used_words_ = words_per_block;  ///< words of block_ already returned
};

}  // namespace isbs
