#pragma once
// The input of fuzz_record_decoder: one byte choosing a campaign of kDecoderCampaigns,
// a slot index (4 bytes, little-endian, taken modulo the campaign's slots), then the
// slot's doubles (cut, or padded with zeros, to the record length). fuzz_record_seeds
// writes such inputs from real runs of the campaigns.

#include <array>
#include <cstddef>
#include <cstdint>

namespace isbs::fuzz {

/// Stratified (fault presence forced per stratum) and importance sampling (weights, a
/// categorical runway input).
inline constexpr std::array kDecoderCampaigns = {ISBS_SOURCE_DIR "/tests/campaigns/stratified.toml",
                                                 ISBS_SOURCE_DIR "/tests/campaigns/attribution-importance.toml"};

inline constexpr std::size_t kSlotIndexBytes = 4;
inline constexpr std::size_t kPrefixBytes = 1 + kSlotIndexBytes;  ///< the campaign byte, the slot index

}  // namespace isbs::fuzz
