#pragma once
// The estimate of a subset simulation (campaigns/subset_simulation.h) and its
// coefficient of variation (Au & Beck 2001, eqs. 17–29). With I_ℓ,c,s = 1[y ≥ b_ℓ] for
// state s of chain c of level ℓ (N = N_c N_s samples):
//     p̂_ℓ = Σ_c,s I_ℓ,c,s / N,        P̂ = Π_ℓ p̂_ℓ,
//     δ_ℓ² = (1 − p̂_ℓ) / (N p̂_ℓ) · (1 + γ_ℓ),   γ_ℓ = 2 Σ_{k=1}^{N_s−1} (1 − k/N_s) ρ_ℓ(k),
//     ρ_ℓ(k) = R_ℓ(k) / R_ℓ(0),  R_ℓ(k) = [Σ_c Σ_{s=1}^{N_s−k} I_ℓ,c,s I_ℓ,c,s+k] / (N − k N_c) − p̂_ℓ²,
// R_ℓ(0) = p̂_ℓ (1 − p̂_ℓ); level 0 is independent sampling (N_s = 1, γ_0 = 0). The CoV
// of P̂ is δ = √(Σ_ℓ δ_ℓ²), which neglects the correlation between levels (Au & Beck
// 2001, eq. 29: a lower bound; the upper bound assumes full correlation). P̂ is
// an estimate with a CoV, not a confidence bound: it is biased by O(1/N) and δ itself
// is estimated. P̂ = 0 (no sample of the last level reached y*) gives δ = +∞.

#include <vector>

#include "subset_simulation.h"

namespace isbs {

struct SubsetEstimate {
    double probability;                      ///< P̂
    double cov;                              ///< δ
    std::vector<double> level_probabilities; ///< p̂_ℓ
    std::vector<double> level_covs;          ///< δ_ℓ
    std::vector<double> thresholds;          ///< b_ℓ (the last is y* when the run finished)
    long evaluations;
    bool finished;
};

SubsetEstimate subset_estimate(const SubsetRun& run);

}  // namespace isbs
