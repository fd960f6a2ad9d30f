#include "subset_estimate.h"

#include <cmath>
#include <cstddef>
#include <limits>

namespace isbs {

namespace {

/// γ_ℓ of one level from its indicators (chain-major), Au & Beck 2001 eq. 27–28.
double chain_correlation_factor(const std::vector<bool>& hits, std::size_t chains, double p) {
    const std::size_t states = hits.size() / chains;
    const double n = static_cast<double>(hits.size());
    const double r0 = p * (1.0 - p);
    if (states < 2 || !(r0 > 0.0)) return 0.0;
    double gamma = 0.0;
    for (std::size_t lag = 1; lag < states; ++lag) {
        double sum = 0.0;
        for (std::size_t c = 0; c < chains; ++c)
            for (std::size_t s = 0; s + lag < states; ++s)
                if (hits[c * states + s] && hits[c * states + s + lag]) sum += 1.0;
        const double r = sum / (n - static_cast<double>(lag * chains)) - p * p;
        gamma += 2.0 * (1.0 - static_cast<double>(lag) / static_cast<double>(states)) * r / r0;
    }
    return gamma;
}

}  // namespace

SubsetEstimate subset_estimate(const SubsetRun& run) {
    SubsetEstimate estimate{1.0, 0.0, {}, {}, {}, run.evaluations, run.finished};
    double variance = 0.0;
    std::vector<bool> hits;
    for (const SubsetLevel& level : run.levels) {
        hits.assign(level.responses.size(), false);
        double count = 0.0;
        for (std::size_t i = 0; i < hits.size(); ++i)
            if (level.responses[i] >= level.threshold) {
                hits[i] = true;
                count += 1.0;
            }
        const double n = static_cast<double>(hits.size());
        const double p = count / n;
        const double gamma = chain_correlation_factor(hits, static_cast<std::size_t>(level.chains), p);
        const double delta_squared =
            p > 0.0 ? (1.0 - p) / (n * p) * (1.0 + gamma) : std::numeric_limits<double>::infinity();
        estimate.probability *= p;
        variance += delta_squared;
        estimate.level_probabilities.push_back(p);
        estimate.level_covs.push_back(std::sqrt(delta_squared));
        estimate.thresholds.push_back(level.threshold);
    }
    estimate.cov = std::sqrt(variance);
    return estimate;
}

}  // namespace isbs
