#include "paired_difference.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "quantiles.h"

namespace isbs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// mean ± the two-sided quantile of `distribution` at `confidence` × se.
template <class Distribution>
MeanInterval around(double mean, double se, const Distribution& distribution, double confidence, long pairs) {
    const double half_width = boost::math::quantile(boost::math::complement(distribution, 0.5 * (1 - confidence))) * se;
    return {mean, mean - half_width, mean + half_width, pairs};
}

MeanInterval replicate_means(const Campaign& campaign, std::span<const Row> a, std::span<const Row> b) {
    std::vector<double> sums(static_cast<std::size_t>(campaign.replicates()), 0.0);
    std::vector<long> counts(sums.size(), 0);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto r = static_cast<std::size_t>(campaign.replicate_of(a[i].run));
        sums[r] += a[i].stop_distance_m - b[i].stop_distance_m;
        ++counts[r];
    }
    std::vector<double> means;
    for (std::size_t r = 0; r < sums.size(); ++r)
        if (counts[r] == campaign.runs / campaign.replicates())
            means.push_back(sums[r] / static_cast<double>(counts[r]));
    MeanInterval interval = mean_interval(means, campaign.confidence);
    interval.n = static_cast<long>(a.size());
    return interval;
}

/// The differences a − b of each stratum's runs.
std::vector<std::vector<double>> differences_by_stratum(const std::vector<Stratum>& strata, std::span<const Row> a,
                                                        std::span<const Row> b) {
    std::vector<std::vector<double>> by_stratum(strata.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        by_stratum[static_cast<std::size_t>(a[i].stratum)].push_back(a[i].stop_distance_m - b[i].stop_distance_m);
    return by_stratum;
}

MeanInterval stratified(const Campaign& campaign, const std::vector<Stratum>& strata, std::span<const Row> a,
                        std::span<const Row> b) {
    const std::vector<std::vector<double>> by_stratum = differences_by_stratum(strata, a, b);
    double total_weight = 0.0;
    for (std::size_t s = 0; s < strata.size(); ++s)
        if (!by_stratum[s].empty()) total_weight += strata[s].weight;
    const auto pairs = static_cast<long>(a.size());
    if (!(total_weight > 0)) return {kNaN, kNaN, kNaN, pairs};
    double mean = 0.0, variance = 0.0, satterthwaite_denominator = 0.0;
    bool spread_known = true;
    for (std::size_t s = 0; s < strata.size(); ++s) {
        if (by_stratum[s].empty() || strata[s].weight == 0.0) continue;
        const Moments m = moments_in_order(by_stratum[s]);
        const double share = strata[s].weight / total_weight;
        mean += share * m.mean;
        if (m.n < 2) {
            spread_known = false;
            continue;
        }
        const double term = share * share * m.sd * m.sd / static_cast<double>(m.n);
        variance += term;
        satterthwaite_denominator += term * term / static_cast<double>(m.n - 1);
    }
    if (!spread_known) return {mean, kNaN, kNaN, pairs};
    if (variance == 0.0) return {mean, mean, mean, pairs};
    const boost::math::students_t_distribution<double> t(variance * variance / satterthwaite_denominator);
    return around(mean, std::sqrt(variance), t, campaign.confidence, pairs);
}

MeanInterval self_normalised(const Campaign& campaign, std::span<const Row> a, std::span<const Row> b) {
    const auto pairs = static_cast<long>(a.size());
    double total = 0.0, weighted_sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        total += a[i].weight;
        weighted_sum += a[i].weight * (a[i].stop_distance_m - b[i].stop_distance_m);
    }
    if (pairs < 2 || !(total > 0)) return {pairs == 0 ? kNaN : weighted_sum / total, kNaN, kNaN, pairs};
    const double mean = weighted_sum / total;
    double squares = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double deviation = a[i].stop_distance_m - b[i].stop_distance_m - mean;
        squares += a[i].weight * a[i].weight * deviation * deviation;
    }
    return around(mean, std::sqrt(squares) / total, boost::math::normal_distribution<double>(), campaign.confidence,
                  pairs);
}

}  // namespace

MeanInterval paired_stop_distance_difference(const Campaign& campaign, const std::vector<Stratum>& strata,
                                             std::span<const Row> a, std::span<const Row> b) {
    if (campaign.in_mode<StratifiedSettings>()) return stratified(campaign, strata, a, b);
    if (campaign.in_mode<ImportanceSettings>()) return self_normalised(campaign, a, b);
    if (campaign.replicated_design()) return replicate_means(campaign, a, b);
    std::vector<double> da, db;
    for (std::size_t i = 0; i < a.size(); ++i) {
        da.push_back(a[i].stop_distance_m);
        db.push_back(b[i].stop_distance_m);
    }
    MeanInterval interval = paired_mean_difference(da, db, campaign.confidence);
    if (interval.n < 2) interval.low = interval.high = kNaN;  // no spread from fewer than two pairs
    return interval;
}

std::vector<StratumDifference> stratum_stop_distance_differences(const Campaign& campaign,
                                                                 const std::vector<Stratum>& strata,
                                                                 std::span<const Row> a, std::span<const Row> b) {
    std::vector<StratumDifference> result;
    if (!campaign.in_mode<StratifiedSettings>()) return result;
    const std::vector<std::vector<double>> by_stratum = differences_by_stratum(strata, a, b);
    for (std::size_t s = 0; s < strata.size(); ++s) {
        if (by_stratum[s].empty()) continue;
        MeanInterval interval = mean_interval(by_stratum[s], campaign.confidence);
        if (interval.n < 2) interval.low = interval.high = kNaN;  // no spread from one run
        result.push_back({strata[s].label, interval});
    }
    return result;
}

}  // namespace isbs
