#pragma once
// First-order and total Sobol' indices from a pick-freeze design (campaigns/
// pick_freeze.h: outputs y in blocks of N rows, yA, yB, then yE_i = f(A_B^(i))).
//
// Total index, Jansen (1999):
//     ST_i = [Σ_k (yA_k − yE_i,k)² / (2N − 1)] / V,   V = Σ_k (yA_k − mean yA)² / (N − 1).
// ½ E[(f(A) − f(A_B^(i)))²] = E[Var(Y | X_~i)] exactly, the numerator is a sum of
// squares (never negative, no cancellation of large means), and it has the smallest
// error of the classic total estimators (Saltelli et al. 2010, Table 2, f).
// First-order index, Martinez (2011), the correlation of the outputs that share x_i:
//     S_i = corr(yB, yE_i) = Σ_k (yB_k − mean yB)(yE_i,k − mean yE_i)
//                            / √(Σ_k (yB_k − mean yB)² Σ_k (yE_i,k − mean yE_i)²).
// Chosen over Saltelli 2010's (1/N) Σ yB (yE_i − yA) / V because it is invariant to the
// output's offset and scale: a stop distance of ≈ 1000 m with a spread of tens of
// metres makes the product forms subtract large terms and their variance grow with
// the mean², while the correlation only sees the centred values; it is also bounded
// in [−1, 1]. The divisors (2N − 1) and (N − 1) are those of OpenTURNS
// (JansenSensitivityAlgorithm, MartinezSensitivityAlgorithm), so that both give the
// same numbers on the same sample (their ratio to ½N differs from 1 by O(1/N), far
// below the sampling error).
//
// Confidence intervals: percentile bootstrap (Efron) over the N base rows — row k of
// every block is resampled together, resample b drawing its N rows with
// floor(u N), u from the stream (seed, stream_id("sobol:bootstrap"), b)
// (random_stream.h); the interval is [q_(α/2), q_(1−α/2)] of the B replicates
// (exact_quantile, quantiles.h). Asymptotically valid (the estimators are smooth
// functions of means). Conventions of intervals.h: an index the data cannot define
// (an output constant over A, or over B or A_B^(i)) is NaN, and when a replicate is
// undefined the interval is (−∞, +∞).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "intervals.h"

namespace isbs {

struct SobolIndices {
    std::vector<double> first;  ///< S_i, Martinez
    std::vector<double> total;  ///< ST_i, Jansen
};

/// The indices of `inputs` inputs from N (inputs + 2) outputs in the pick-freeze layout.
/// Throws std::invalid_argument unless outputs.size() = N (inputs + 2) with N ≥ 2.
SobolIndices sobol_indices(std::span<const double> outputs, std::size_t inputs);

struct SobolIndexEstimate {
    double first;
    Interval first_ci;
    double total;
    Interval total_ci;
};

struct BootstrapSettings {
    long resamples = 1000;
    double confidence = 0.95;
    std::uint64_t seed = 0;
};

/// sobol_indices with percentile bootstrap intervals, one entry per input. Throws
/// std::invalid_argument as sobol_indices, and for resamples < 1 or confidence outside (0, 1).
std::vector<SobolIndexEstimate> sobol_indices_with_bootstrap(std::span<const double> outputs, std::size_t inputs,
                                                             const BootstrapSettings& settings);

}  // namespace isbs
