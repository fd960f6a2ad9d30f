#pragma once
// The uniforms a run's draws are made of (campaigns/README.md "Designs"). A run draws,
// in this order, each campaign input, then for each fault its presence, onset, each
// parameter and (sensor faults) its mode; draw i of run k is the quantile function of
// its distribution at a uniform u_i(k), which comes from
//   random (every mode but sensitivity): the stream (seed, stream_id(name_i), k)
//       (random_stream.h) — independent draws, the same bits as before designs existed;
//   lhs, sobol (monte-carlo): R independent randomisations (replicates) of one design of
//       n = runs / R points over the d uncertain draws: run k is point k mod n of
//       replicate r = k div n, a Latin hypercube (latin_hypercube.h, stream
//       "design:lhs:<r>") or the scrambled Sobol' sequence (sobol_sequence.h, stream
//       "design:sobol:<r>"); the other draws take their stream as in random;
//   sensitivity: the pick-freeze design (pick_freeze.h) of N = base_samples rows: run
//       e = b N + k takes block b of base row k, whose A and B rows are the uniforms
//       (seed, stream_id(name_i), 2k) and (…, 2k + 1) of the d uncertain draws.
// A draw is uncertain when its distribution has more than one value: a fixed value, a
// categorical of one name or a presence of probability 0 or 1 is not, and takes no
// design dimension (nor a sensitivity index).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "campaign.h"
#include "latin_hypercube.h"
#include "sobol_sequence.h"

namespace isbs {

/// One draw of a run.
struct RunDraw {
    std::string label;       ///< as reports name it: the input key, or <fault>.present / .onset_s / .<parameter> / .mode
    std::uint64_t stream;    ///< stream_id of "input:<key>" or "fault:<name>:<what>" (sampler.h)
    bool uncertain;
};

/// Every draw of a run of `campaign`, in the order above.
std::vector<RunDraw> run_draws(const Campaign& campaign);

/// The labels of the uncertain draws: the inputs of a sensitivity analysis, in index order.
std::vector<std::string> uncertain_draw_labels(const Campaign& campaign);

/// u_i(k) for every draw i of run k, as a pure function of (seed, k).
class RunUniforms {
public:
    /// Builds the designs (an lhs replicate holds n × d permutation entries).
    explicit RunUniforms(const Campaign& campaign);

    std::size_t draws() const noexcept { return draws_.size(); }

    /// Writes u_i(run) to out[i]; `scratch` is reused (2 d doubles in sensitivity mode).
    void fill(long run, std::span<double> out, std::vector<double>& scratch) const;

private:
    const Campaign& campaign_;
    std::vector<RunDraw> draws_;
    std::vector<std::size_t> uncertain_;   ///< draw index of design dimension j
    long points_per_replicate_ = 0;
    std::vector<LatinHypercube> lhs_;      ///< per replicate
    std::vector<ScrambledSobol> sobol_;    ///< per replicate
};

}  // namespace isbs
