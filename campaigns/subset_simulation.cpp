#include "subset_simulation.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "distribution.h"
#include "random_stream.h"

namespace isbs {

namespace {

double standard_normal(RandomStream& stream) {
    static const NormalDistribution standard{.mean = 0.0, .sd = 1.0};
    return standard.quantile(stream.uniform());
}

bool whole(double x) { return std::abs(x - std::round(x)) < 1e-9 * std::max(1.0, std::abs(x)); }

void check(std::size_t dimensions, const SubsetSettings& settings) {
    const double p0 = settings.level_probability;
    if (dimensions < 1 || settings.samples_per_level < 2 || !(p0 > 0.0 && p0 < 1.0) ||
        !whole_level_sizes(settings.samples_per_level, p0) || settings.max_levels < 1 ||
        !(settings.proposal_half_width > 0.0))
        throw std::invalid_argument(
            "subset simulation needs d >= 1, N >= 2, p0 in (0, 1) with p0 N and 1/p0 whole, max_levels >= 1 and a "
            "proposal half-width > 0");
}

/// The samples of one level: points row-major, responses in the same order.
struct LevelSamples {
    std::vector<double> points;
    std::vector<double> responses;
};

/// The N_c indices of the largest responses, index order among ties.
std::vector<std::size_t> largest(const std::vector<double>& responses, std::size_t count) {
    std::vector<std::size_t> order(responses.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return responses[a] > responses[b]; });
    order.resize(count);
    return order;
}

/// N_c chains of N_s states from the seeds, conditional on g ≥ threshold (modified Metropolis).
LevelSamples run_chains(const LevelSamples& previous, const std::vector<std::size_t>& seeds, std::size_t dimensions,
                        std::size_t states, double threshold, int level, const BatchResponse& response,
                        const SubsetSettings& settings, long& evaluations) {
    const std::size_t chains = seeds.size();
    LevelSamples next{std::vector<double>(chains * states * dimensions), std::vector<double>(chains * states)};
    std::vector<RandomStream> streams;
    streams.reserve(chains);
    for (std::size_t c = 0; c < chains; ++c) {
        streams.emplace_back(settings.seed, stream_id("subset:chains"), (static_cast<std::uint64_t>(level) << 32) + c);
        std::copy_n(previous.points.begin() + static_cast<std::ptrdiff_t>(seeds[c] * dimensions), dimensions,
                    next.points.begin() + static_cast<std::ptrdiff_t>(c * states * dimensions));
        next.responses[c * states] = previous.responses[seeds[c]];
    }
    std::vector<double> candidates, candidate_responses;
    std::vector<std::size_t> moved;  // chains whose candidate differs from their state
    for (std::size_t s = 1; s < states; ++s) {
        candidates.clear();
        moved.clear();
        for (std::size_t c = 0; c < chains; ++c) {
            const auto current = next.points.begin() + static_cast<std::ptrdiff_t>((c * states + s - 1) * dimensions);
            const auto state = next.points.begin() + static_cast<std::ptrdiff_t>((c * states + s) * dimensions);
            std::copy_n(current, dimensions, state);
            bool any_moved = false;
            for (std::size_t k = 0; k < dimensions; ++k) {
                const double u = current[static_cast<std::ptrdiff_t>(k)];
                const double xi = u + settings.proposal_half_width * (2.0 * streams[c].uniform() - 1.0);
                if (streams[c].uniform() < std::exp(0.5 * (u * u - xi * xi))) {
                    state[static_cast<std::ptrdiff_t>(k)] = xi;
                    any_moved = true;
                }
            }
            next.responses[c * states + s] = next.responses[c * states + s - 1];
            if (any_moved) {
                moved.push_back(c);
                candidates.insert(candidates.end(), state, state + static_cast<std::ptrdiff_t>(dimensions));
            }
        }
        candidate_responses.resize(moved.size());
        response(candidates, candidate_responses);
        evaluations += static_cast<long>(moved.size());
        for (std::size_t m = 0; m < moved.size(); ++m) {
            const std::size_t c = moved[m];
            const auto state = next.points.begin() + static_cast<std::ptrdiff_t>((c * states + s) * dimensions);
            if (candidate_responses[m] >= threshold) {
                next.responses[c * states + s] = candidate_responses[m];
            } else {  // rejected: the chain stays where it was
                const auto current = state - static_cast<std::ptrdiff_t>(dimensions);
                std::copy(current, state, state);
            }
        }
    }
    return next;
}

}  // namespace

bool whole_level_sizes(long samples_per_level, double level_probability) {
    const double chains = level_probability * static_cast<double>(samples_per_level);
    return whole(chains) && chains >= 1.0 && whole(1.0 / level_probability);
}

SubsetRun subset_simulation(std::size_t dimensions, double failure_threshold, const BatchResponse& response,
                            const SubsetSettings& settings) {
    check(dimensions, settings);
    const auto n = static_cast<std::size_t>(settings.samples_per_level);
    const auto chains = static_cast<std::size_t>(std::llround(settings.level_probability * static_cast<double>(n)));
    const auto states = static_cast<std::size_t>(std::llround(1.0 / settings.level_probability));

    LevelSamples samples{std::vector<double>(n * dimensions), std::vector<double>(n)};
    for (std::size_t k = 0; k < n; ++k) {
        RandomStream stream(settings.seed, stream_id("subset:level-0"), k);
        for (std::size_t j = 0; j < dimensions; ++j) samples.points[k * dimensions + j] = standard_normal(stream);
    }
    response(samples.points, samples.responses);
    SubsetRun run{failure_threshold, {}, false, static_cast<long>(n)};
    long level_chains = static_cast<long>(n);
    for (int level = 0;; ++level) {
        const auto failures = std::count_if(samples.responses.begin(), samples.responses.end(),
                                            [&](double y) { return y >= failure_threshold; });
        run.finished = static_cast<std::size_t>(failures) >= chains;
        const std::vector<std::size_t> seeds = largest(samples.responses, chains);
        const double threshold = run.finished ? failure_threshold : samples.responses[seeds.back()];
        run.levels.push_back({threshold, level_chains, samples.responses});
        if (run.finished || level + 1 == settings.max_levels) break;
        samples = run_chains(samples, seeds, dimensions, states, threshold, level + 1, response, settings, run.evaluations);
        level_chains = static_cast<long>(chains);
    }
    return run;
}

}  // namespace isbs
