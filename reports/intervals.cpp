#include "intervals.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "quantiles.h"

namespace isbs {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require(bool condition, const char* message) {
    if (!condition) throw std::invalid_argument(message);
}

/// α = 1 − confidence, for a confidence in (0, 1).
double miss_probability(double confidence) {
    require(confidence > 0.0 && confidence < 1.0, "confidence must be in (0, 1)");
    return 1.0 - confidence;
}

/// Clopper–Pearson at miss probability α (each tail α/2). The upper bound uses the
/// complementary inverse, Beta⁻¹(1−α/2; a, b) = ibetac_inv(a, b, α/2), so α/2 is
/// never rounded through 1 − α/2.
Interval clopper_pearson_at(long events, long trials, double alpha) {
    require(trials >= 0 && events >= 0 && events <= trials, "need 0 <= events <= trials");
    const double k = static_cast<double>(events);
    const double n = static_cast<double>(trials);
    const double low = events == 0 ? 0.0 : boost::math::ibeta_inv(k, n - k + 1.0, 0.5 * alpha);
    const double high = events == trials ? 1.0 : boost::math::ibetac_inv(k + 1.0, n - k, 0.5 * alpha);
    return {low, high};
}

bool is_probability(double x) { return x >= 0.0 && x <= 1.0; }

}  // namespace

Interval clopper_pearson(long events, long trials, double confidence) {
    return clopper_pearson_at(events, trials, miss_probability(confidence));
}

StratifiedEstimate stratified_estimate(std::span<const StratumCount> strata, double residual_mass,
                                       double confidence) {
    const double alpha = miss_probability(confidence);
    require(is_probability(residual_mass), "residual mass must be in [0, 1]");
    long counting = 0;
    for (const StratumCount& s : strata) {
        require(is_probability(s.weight), "stratum weight must be in [0, 1]");
        require(s.trials >= 0 && s.events >= 0 && s.events <= s.trials, "need 0 <= events <= trials in a stratum");
        if (s.weight > 0.0 && s.trials > 0) ++counting;
    }
    const double alpha_per_stratum = alpha / static_cast<double>(std::max(counting, 1L));  // unused when m = 0

    StratifiedEstimate result{0.0, 0.0, 0.0, residual_mass, {}};
    for (const StratumCount& s : strata) {
        if (s.weight == 0.0) {
            result.stratum_bounds.push_back({0.0, 0.0});
            continue;
        }
        if (s.trials == 0) {
            result.stratum_bounds.push_back({0.0, 0.0});
            result.residual_mass += s.weight;
            continue;
        }
        const Interval bounds = clopper_pearson_at(s.events, s.trials, alpha_per_stratum);
        result.stratum_bounds.push_back(bounds);
        result.estimate += s.weight * (static_cast<double>(s.events) / static_cast<double>(s.trials));
        result.low += s.weight * bounds.low;
        result.high += s.weight * bounds.high;
    }
    result.high = std::min(1.0, result.high + result.residual_mass);
    return result;
}

WeightedEstimate weighted_estimate(std::span<const double> likelihood_ratios, std::span<const std::uint8_t> events) {
    require(likelihood_ratios.size() == events.size(), "one likelihood ratio per event flag");
    std::vector<double> contributions(likelihood_ratios.size());  // L_j 1[event_j]
    double sum = 0.0;
    double sum_of_squares = 0.0;
    for (std::size_t j = 0; j < likelihood_ratios.size(); ++j) {
        const double ratio = likelihood_ratios[j];
        require(std::isfinite(ratio) && ratio >= 0.0, "likelihood ratios must be finite and >= 0");
        sum += ratio;
        sum_of_squares += ratio * ratio;
        contributions[j] = events[j] != 0 ? ratio : 0.0;
    }
    const Moments m = moments_in_order(contributions);
    return {m.mean, sum_of_squares > 0.0 ? sum * sum / sum_of_squares : kNaN,
            m.sd / std::sqrt(static_cast<double>(m.n))};
}

double mcnemar_exact_p(long only_a, long only_b) {
    require(only_a >= 0 && only_b >= 0, "discordant counts must be >= 0");
    if (only_a + only_b == 0) return 1.0;
    const boost::math::binomial_distribution<double> fair(static_cast<double>(only_a + only_b), 0.5);
    const double tail = boost::math::cdf(fair, static_cast<double>(std::min(only_a, only_b)));
    return std::min(1.0, 2.0 * tail);
}

MeanInterval mean_interval(std::span<const double> values, double confidence) {
    const double alpha = miss_probability(confidence);
    const Moments m = moments_in_order(values);
    if (m.n < 2) return {m.mean, -kInfinity, kInfinity, m.n};
    const boost::math::students_t_distribution<double> t(static_cast<double>(m.n - 1));
    const double half_width =
        boost::math::quantile(boost::math::complement(t, 0.5 * alpha)) * m.sd / std::sqrt(static_cast<double>(m.n));
    return {m.mean, m.mean - half_width, m.mean + half_width, m.n};
}

MeanInterval paired_mean_difference(std::span<const double> a, std::span<const double> b, double confidence) {
    require(a.size() == b.size(), "paired samples must have the same length");
    std::vector<double> differences(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) differences[i] = a[i] - b[i];
    return mean_interval(differences, confidence);
}

}  // namespace isbs
