#pragma once
// Subset simulation (Au & Beck 2001) in standard normal space: P(Y ≥ y*) for a
// response Y = g(U), U ~ N(0, I_d), through nested levels F_ℓ = {g ≥ b_ℓ},
// b_1 < b_2 < … < y*, each with conditional probability ≈ p0:
//   level 0: N independent points (a direct Monte Carlo sample);
//   threshold: b_ℓ = the N_c-th largest response of the level, N_c = p0 N; the level
//     is the last one when at least N_c responses reach y*;
//   next level: the N_c points with the largest responses (index order among ties)
//     seed N_c Markov chains of N_s = 1/p0 states each (the seed is the first), by
//     component-wise modified Metropolis (Au & Beck 2001): for each coordinate,
//     candidate ξ_k = u_k + w (2 v − 1), v uniform, w = proposal_half_width, accepted
//     with probability min(1, φ(ξ_k)/φ(u_k)), else ξ_k = u_k; the candidate point is
//     accepted when g(ξ) ≥ b_ℓ (a candidate equal to the current point is not
//     evaluated again). The chain states are conditional samples of U given F_ℓ.
// Responses are evaluated in batches (level 0 at once, then one chain step of all
// chains), so a campaign can run a batch on its engine; runs that fail to stop count
// as exceeding by returning +∞. Random numbers: level 0 point k from the stream
// (seed, stream_id("subset:level-0"), k), chain c of level ℓ ≥ 1 from
// (seed, stream_id("subset:chains"), ℓ 2^32 + c) (random_stream.h): the result is a
// pure function of the seed and the response. The estimate and its coefficient of
// variation are in reports/subset_estimate.h.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace isbs {

struct SubsetSettings {
    long samples_per_level = 1000;     ///< N; p0 N and 1/p0 must be whole numbers
    double level_probability = 0.1;    ///< p0
    int max_levels = 30;               ///< a run stops (unfinished) after this many levels
    double proposal_half_width = 1.0;  ///< w, in standard deviations
    std::uint64_t seed = 0;
};

/// g for a batch: points row-major (count × d standard normal coordinates) → responses.
using BatchResponse = std::function<void(std::span<const double> points, std::span<double> responses)>;

struct SubsetLevel {
    double threshold;               ///< b_ℓ, or y* for the last level
    long chains;                    ///< N_c chains of responses.size() / chains states (level 0: N chains of 1)
    std::vector<double> responses;  ///< chain-major: state s of chain c at c · N_s + s
};

struct SubsetRun {
    double failure_threshold;  ///< y*
    std::vector<SubsetLevel> levels;
    bool finished;             ///< the last level reached y* (else max_levels stopped it)
    long evaluations;          ///< responses computed (the landings spent)
};

/// Whether a level of N samples splits into p0 N ≥ 1 chains of 1/p0 states: both whole numbers.
bool whole_level_sizes(long samples_per_level, double level_probability);

/// Throws std::invalid_argument for dimensions < 1, N < 2, p0 outside (0, 1) or p0 N,
/// 1/p0 not whole numbers, max_levels < 1, or w ≤ 0.
SubsetRun subset_simulation(std::size_t dimensions, double failure_threshold, const BatchResponse& response,
                            const SubsetSettings& settings);

}  // namespace isbs
