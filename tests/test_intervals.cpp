// reports/intervals.h: known answers, and coverage — exact where it can be summed,
// else simulated with a fixed splitmix64 stream (reproducible bits, no std::
// distributions).
//
// Monte Carlo allowance: over N independent experiments the observed coverage of an
// interval whose true coverage is c ≥ 0.95 has sd ≤ √(0.95 · 0.05 / N) (0.0049 at
// N = 2000). The checks allow 3 sd (0.0146): a valid interval fails with probability
// ≈ 0.1 % per check, while an invalid one at ≤ 0.93 fails with high probability;
// the Wald interval at p = 1e-4 (coverage ≈ 0.10) is shown to fail by far.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "coverage_support.h"
#include "intervals.h"

using isbs::test::kAllowance;
using isbs::test::kExperiments;
using isbs::test::kNominal;
using isbs::test::SplitMix64;

namespace {

using isbs::Interval;



/// Whether [low, high] of an Interval, StratifiedEstimate or MeanInterval holds truth.
template <class Bounds>
bool covers(const Bounds& bounds, double truth) {
    return bounds.low <= truth && truth <= bounds.high;
}

/// Exact coverage P(L_K ≤ p ≤ U_K), K ~ Bin(n, p): the covering k form one run
/// [k_first, k_last] because both bounds increase with k.
double exact_coverage(const std::vector<Interval>& by_events, double p) {
    const auto n = static_cast<long>(by_events.size()) - 1;
    long k_first = 0;
    while (k_first <= n && !covers(by_events[static_cast<std::size_t>(k_first)], p)) ++k_first;
    long k_last = k_first;
    while (k_last + 1 <= n && covers(by_events[static_cast<std::size_t>(k_last + 1)], p)) ++k_last;
    if (k_first > n) return 0.0;
    const boost::math::binomial_distribution<double> events(static_cast<double>(n), p);
    const double below = k_first == 0 ? 0.0 : boost::math::cdf(events, static_cast<double>(k_first - 1));
    return boost::math::cdf(events, static_cast<double>(k_last)) - below;
}

/// The normal-approximation interval the spec forbids: here only to show that the
/// coverage experiment detects an invalid method.
Interval wald(long events, long trials) {
    const double p = static_cast<double>(events) / static_cast<double>(trials);
    const double half = 1.959963984540054 * std::sqrt(p * (1.0 - p) / static_cast<double>(trials));
    return {p - half, p + half};
}

}  // namespace

TEST_CASE("clopper_pearson: known answers", "[reports][intervals]") {
    const Interval zero_of_ten = isbs::clopper_pearson(0, 10, 0.95);
    CHECK(zero_of_ten.low == 0.0);
    CHECK(zero_of_ten.high == Approx(0.3084971078187608).epsilon(1e-12));

    const Interval half = isbs::clopper_pearson(5, 10, 0.95);
    CHECK(half.low == Approx(0.187086028447399).epsilon(1e-12));
    CHECK(half.high == Approx(0.812913971552601).epsilon(1e-12));

    const Interval one_of_thousand = isbs::clopper_pearson(1, 1000, 0.95);
    CHECK(one_of_thousand.low == Approx(2.5317487491294e-5).epsilon(1e-11));
    CHECK(one_of_thousand.high == Approx(0.00555892427982667).epsilon(1e-12));

    const Interval three_of_hundred = isbs::clopper_pearson(3, 100, 0.95);
    CHECK(three_of_hundred.low == Approx(0.00622997153830639).epsilon(1e-12));
    CHECK(three_of_hundred.high == Approx(0.08517605297428).epsilon(1e-12));

    const Interval all_of_ten = isbs::clopper_pearson(10, 10, 0.95);
    CHECK(all_of_ten.low == Approx(0.691502892181239).epsilon(1e-12));
    CHECK(all_of_ten.high == 1.0);
}

TEST_CASE("clopper_pearson: closed forms at k = 0 and k = n, and n = 0", "[reports][intervals]") {
    for (const long n : {1L, 7L, 1000L, 1000000L}) {
        for (const double confidence : {0.9, 0.95, 0.999}) {
            const double bound = std::pow(0.5 * (1.0 - confidence), 1.0 / static_cast<double>(n));
            CHECK(isbs::clopper_pearson(0, n, confidence).high == Approx(1.0 - bound).epsilon(1e-10));
            CHECK(isbs::clopper_pearson(n, n, confidence).low == Approx(bound).epsilon(1e-12));
        }
    }
    const Interval nothing = isbs::clopper_pearson(0, 0, 0.95);
    CHECK(nothing.low == 0.0);
    CHECK(nothing.high == 1.0);
}

TEST_CASE("clopper_pearson: bad arguments throw", "[reports][intervals]") {
    CHECK_THROWS_AS(isbs::clopper_pearson(-1, 10, 0.95), std::invalid_argument);
    CHECK_THROWS_AS(isbs::clopper_pearson(11, 10, 0.95), std::invalid_argument);
    CHECK_THROWS_AS(isbs::clopper_pearson(0, -1, 0.95), std::invalid_argument);
    CHECK_THROWS_AS(isbs::clopper_pearson(1, 10, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(isbs::clopper_pearson(1, 10, 0.0), std::invalid_argument);
}

TEST_CASE("clopper_pearson: exact coverage is at least 95 % for every p", "[reports][intervals][coverage]") {
    for (const long n : {1L, 10L, 100L, 1000L}) {
        std::vector<Interval> by_events;
        for (long k = 0; k <= n; ++k) by_events.push_back(isbs::clopper_pearson(k, n, kNominal));
        double worst = 1.0;
        for (int i = 0; i <= 240; ++i) {  // p from 1e-6 to 0.5, log-spaced, and mirrored near 1
            const double p = std::pow(10.0, -6.0 + 6.0 * i / 240.0) * 0.5;
            worst = std::min({worst, exact_coverage(by_events, p), exact_coverage(by_events, 1.0 - p)});
        }
        INFO("n = " << n);
        CHECK(worst >= kNominal - 1e-12);  // the exact guarantee, up to the rounding of the CDF
    }
}

TEST_CASE("clopper_pearson: simulated coverage with mostly zero events, mid and near 1",
          "[reports][intervals][coverage]") {
    constexpr long kTrials = 1000;
    for (const double p : {1e-4, 0.3, 1.0 - 1e-4}) {
        SplitMix64 random(0x5eed0001);
        int covered = 0;
        int wald_covered = 0;
        int zero_events = 0;
        for (int e = 0; e < kExperiments; ++e) {
            const long k = random.binomial(kTrials, p);
            covered += covers(isbs::clopper_pearson(k, kTrials, kNominal), p) ? 1 : 0;
            wald_covered += covers(wald(k, kTrials), p) ? 1 : 0;
            zero_events += k == 0 ? 1 : 0;
        }
        const double coverage = covered / double{kExperiments};
        INFO("p = " << p << ", experiments with zero events: " << zero_events);
        CHECK(coverage >= kNominal - kAllowance);
        if (p == 1e-4) {
            CHECK(zero_events > kExperiments * 8 / 10);  // the regime the spec is about
            CHECK(wald_covered / double{kExperiments} < kNominal - kAllowance);
        }
    }
}

TEST_CASE("stratified_estimate: point, Bonferroni bounds, residual", "[reports][intervals][stratified]") {
    const std::array<isbs::StratumCount, 2> strata{{{0.9, 0, 1000}, {0.1, 4, 100}}};
    const isbs::StratifiedEstimate s = isbs::stratified_estimate(strata, 0.001, 0.95);
    const Interval first = isbs::clopper_pearson(0, 1000, 1.0 - 0.05 / 2);
    const Interval second = isbs::clopper_pearson(4, 100, 1.0 - 0.05 / 2);
    CHECK(s.estimate == Approx(0.1 * 0.04));
    CHECK(s.low == Approx(0.9 * first.low + 0.1 * second.low));
    CHECK(s.high == Approx(0.9 * first.high + 0.1 * second.high + 0.001));
    CHECK(s.residual_mass == 0.001);

    SECTION("one stratum of weight 1 is Clopper–Pearson") {
        const std::array<isbs::StratumCount, 1> one{{{1.0, 3, 100}}};
        const isbs::StratifiedEstimate single = isbs::stratified_estimate(one, 0.0, 0.95);
        CHECK(single.low == Approx(0.00622997153830639).epsilon(1e-12));
        CHECK(single.high == Approx(0.08517605297428).epsilon(1e-12));
    }
    SECTION("a stratum of weight 0 spends no share of alpha") {
        const std::array<isbs::StratumCount, 3> with_zero{{{0.9, 0, 1000}, {0.0, 7, 10}, {0.1, 4, 100}}};
        const isbs::StratifiedEstimate same = isbs::stratified_estimate(with_zero, 0.001, 0.95);
        CHECK(same.estimate == s.estimate);
        CHECK(same.low == s.low);
        CHECK(same.high == s.high);
    }
    SECTION("an unsampled stratum's weight joins the residual") {
        const std::array<isbs::StratumCount, 3> unsampled{{{0.9, 0, 1000}, {0.1, 4, 100}, {0.002, 0, 0}}};
        const isbs::StratifiedEstimate wider = isbs::stratified_estimate(unsampled, 0.001, 0.95);
        CHECK(wider.estimate == s.estimate);
        CHECK(wider.low == s.low);
        CHECK(wider.residual_mass == Approx(0.003));
        CHECK(wider.high == Approx(s.high + 0.002));
    }
    SECTION("the upper bound stops at 1") {
        const std::array<isbs::StratumCount, 1> tiny{{{0.5, 1, 1}}};
        CHECK(isbs::stratified_estimate(tiny, 0.5, 0.95).high == 1.0);
    }
    SECTION("no strata: the residual alone") {
        const isbs::StratifiedEstimate empty = isbs::stratified_estimate({}, 0.01, 0.95);
        CHECK(empty.estimate == 0.0);
        CHECK(empty.low == 0.0);
        CHECK(empty.high == 0.01);
    }
    SECTION("bad arguments throw") {
        const std::array<isbs::StratumCount, 1> negative{{{-0.1, 0, 10}}};
        const std::array<isbs::StratumCount, 1> too_many{{{0.5, 11, 10}}};
        CHECK_THROWS_AS(isbs::stratified_estimate(negative, 0.0, 0.95), std::invalid_argument);
        CHECK_THROWS_AS(isbs::stratified_estimate(too_many, 0.0, 0.95), std::invalid_argument);
        CHECK_THROWS_AS(isbs::stratified_estimate(strata, 1.5, 0.95), std::invalid_argument);
        CHECK_THROWS_AS(isbs::stratified_estimate(strata, 0.0, 1.0), std::invalid_argument);
    }
}

TEST_CASE("stratified_estimate: simulated coverage on 3 strata with small rates and a residual",
          "[reports][intervals][stratified][coverage]") {
    const std::array<double, 3> weights{0.97, 0.025, 0.0049};
    const std::array<double, 3> rates{2e-4, 0.01, 0.2};
    const std::array<long, 3> trials{3000, 400, 100};
    constexpr double kResidual = 1e-4;
    double inside = 0.0;  // Σ w_s p_s: the truth when the residual never has the event
    for (std::size_t s = 0; s < 3; ++s) inside += weights[s] * rates[s];

    SplitMix64 random(0x5eed0002);
    int covered = 0;
    int all_zero_first = 0;
    for (int e = 0; e < kExperiments; ++e) {
        std::array<isbs::StratumCount, 3> counts{};
        for (std::size_t s = 0; s < 3; ++s) counts[s] = {weights[s], random.binomial(trials[s], rates[s]), trials[s]};
        const isbs::StratifiedEstimate estimate = isbs::stratified_estimate(counts, kResidual, kNominal);
        // Covered whatever the residual's event rate: [inside, inside + r] ⊂ [low, high].
        covered += covers(estimate, inside) && covers(estimate, inside + kResidual) ? 1 : 0;
        all_zero_first += counts[0].events == 0 ? 1 : 0;
    }
    const double coverage = covered / double{kExperiments};
    INFO("experiments with zero events in the dominant stratum: " << all_zero_first);
    CHECK(coverage >= kNominal - kAllowance);
}

TEST_CASE("weighted_estimate: known values", "[reports][intervals][importance]") {
    const std::vector<double> ratios{2.0, 0.5, 1.0, 1.0};
    const std::vector<std::uint8_t> events{1, 0, 1, 0};
    const isbs::WeightedEstimate w = isbs::weighted_estimate(ratios, events);
    CHECK(w.estimate == Approx(0.75));
    CHECK(w.effective_sample_size == Approx(4.5 * 4.5 / 6.25));
    CHECK(w.standard_error == Approx(std::sqrt(2.75 / 3.0) / 2.0));

    const std::vector<double> equal(8, 1.0);
    CHECK(isbs::weighted_estimate(equal, std::vector<std::uint8_t>(8, 0)).effective_sample_size == Approx(8.0));

    const isbs::WeightedEstimate none = isbs::weighted_estimate({}, {});
    CHECK(std::isnan(none.estimate));
    CHECK(std::isnan(none.effective_sample_size));
    CHECK(std::isnan(none.standard_error));
    const std::vector<double> one_ratio{3.0};
    const std::vector<std::uint8_t> one_event{1};
    CHECK(std::isnan(isbs::weighted_estimate(one_ratio, one_event).standard_error));

    const std::vector<double> negative{-1.0};
    CHECK_THROWS_AS(isbs::weighted_estimate(negative, one_event), std::invalid_argument);
    CHECK_THROWS_AS(isbs::weighted_estimate(ratios, one_event), std::invalid_argument);
}

TEST_CASE("weighted_estimate: unbiased in simulated importance sampling, and the stratified interval covers",
          "[reports][intervals][importance][coverage]") {
    // Two independent faults, true probabilities p, sampled with q; the event rate
    // depends on the fault combination {none, A only, B only, both}.
    constexpr double pA = 1e-3;
    constexpr double pB = 2e-3;
    constexpr double qA = 0.1;
    constexpr double qB = 0.1;
    const std::array<double, 4> true_mass{(1 - pA) * (1 - pB), pA * (1 - pB), (1 - pA) * pB, pA * pB};
    const std::array<double, 4> sampled_mass{(1 - qA) * (1 - qB), qA * (1 - qB), (1 - qA) * qB, qA * qB};
    const std::array<double, 4> event_rate{0.0, 0.05, 0.02, 0.6};
    double truth = 0.0;
    for (std::size_t c = 0; c < 4; ++c) truth += true_mass[c] * event_rate[c];

    constexpr int kCampaigns = 1000;
    constexpr int kRuns = 2000;
    SplitMix64 random(0x5eed0003);
    std::vector<double> ratios(kRuns);
    std::vector<std::uint8_t> events(kRuns);
    double sum = 0.0, sum_of_squares = 0.0, reported_variance = 0.0;
    int stratified_covered = 0;
    for (int campaign = 0; campaign < kCampaigns; ++campaign) {
        std::array<isbs::StratumCount, 4> strata{};
        for (std::size_t c = 0; c < 4; ++c) strata[c].weight = true_mass[c];
        for (std::size_t j = 0; j < kRuns; ++j) {
            const bool a = random.bernoulli(qA);
            const bool b = random.bernoulli(qB);
            const std::size_t combination = (a ? 1U : 0U) + (b ? 2U : 0U);
            ratios[j] = true_mass[combination] / sampled_mass[combination];
            events[j] = random.bernoulli(event_rate[combination]) ? 1 : 0;
            strata[combination].trials += 1;
            strata[combination].events += events[j];
        }
        const isbs::WeightedEstimate w = isbs::weighted_estimate(ratios, events);
        sum += w.estimate;
        sum_of_squares += w.estimate * w.estimate;
        reported_variance += w.standard_error * w.standard_error;
        stratified_covered += covers(isbs::stratified_estimate(strata, 0.0, kNominal), truth) ? 1 : 0;
    }
    const double mean = sum / kCampaigns;
    const double spread = std::sqrt((sum_of_squares - kCampaigns * mean * mean) / (kCampaigns - 1));
    const double rms_standard_error = std::sqrt(reported_variance / kCampaigns);
    INFO("truth " << truth << ", mean estimate " << mean << ", spread " << spread << ", rms SE "
                  << rms_standard_error);
    CHECK(std::fabs(mean - truth) <= 4.0 * spread / std::sqrt(double{kCampaigns}));
    CHECK(rms_standard_error == Approx(spread).epsilon(0.10));  // the SE describes the spread
    const double campaign_allowance = 3.0 * std::sqrt(kNominal * (1 - kNominal) / kCampaigns);
    CHECK(stratified_covered / double{kCampaigns} >= kNominal - campaign_allowance);
}

TEST_CASE("mcnemar_exact_p: known values", "[reports][intervals][paired]") {
    CHECK(isbs::mcnemar_exact_p(0, 0) == 1.0);
    CHECK(isbs::mcnemar_exact_p(0, 5) == Approx(0.0625).epsilon(1e-12));
    CHECK(isbs::mcnemar_exact_p(1, 9) == Approx(0.021484375).epsilon(1e-12));
    CHECK(isbs::mcnemar_exact_p(8, 2) == Approx(0.109375).epsilon(1e-12));
    CHECK(isbs::mcnemar_exact_p(40, 60) == Approx(0.05688793364098079).epsilon(1e-10));
    CHECK(isbs::mcnemar_exact_p(25, 10) == Approx(0.01667384780012071).epsilon(1e-10));
    CHECK(isbs::mcnemar_exact_p(3, 3) == 1.0);
    CHECK(isbs::mcnemar_exact_p(10, 25) == isbs::mcnemar_exact_p(25, 10));
    CHECK_THROWS_AS(isbs::mcnemar_exact_p(-1, 3), std::invalid_argument);
}

TEST_CASE("paired_mean_difference: known values and degenerate sizes", "[reports][intervals][paired]") {
    const std::vector<double> a{3.0, 5.0, 7.0, 9.0, 11.0};
    const std::vector<double> b{2.0, 3.0, 4.0, 5.0, 6.0};  // d = 1, 2, 3, 4, 5
    const isbs::MeanInterval five = isbs::paired_mean_difference(a, b, 0.95);
    CHECK(five.n == 5);
    CHECK(five.mean == Approx(3.0));
    CHECK(five.low == Approx(1.0367568385224424).epsilon(1e-12));
    CHECK(five.high == Approx(4.963243161477558).epsilon(1e-12));

    const std::vector<double> d{0.5, -0.2, 1.1, 0.3, 0.9, -0.4, 0.7, 0.2, 0.6, 0.3};
    const std::vector<double> zeros(d.size(), 0.0);
    const isbs::MeanInterval ten = isbs::paired_mean_difference(d, zeros, 0.90);
    CHECK(ten.mean == Approx(0.4));
    CHECK(ten.low == Approx(0.1308658354750098).epsilon(1e-12));
    CHECK(ten.high == Approx(0.6691341645249902).epsilon(1e-12));

    const isbs::MeanInterval same = isbs::paired_mean_difference(a, a, 0.95);
    CHECK(same.low == 0.0);
    CHECK(same.high == 0.0);

    const std::vector<double> one_a{2.0}, one_b{0.5};
    const isbs::MeanInterval one = isbs::paired_mean_difference(one_a, one_b, 0.95);
    CHECK(one.mean == 1.5);
    CHECK(one.low == -std::numeric_limits<double>::infinity());
    CHECK(one.high == std::numeric_limits<double>::infinity());
    const isbs::MeanInterval none = isbs::paired_mean_difference({}, {}, 0.95);
    CHECK(none.n == 0);
    CHECK(std::isnan(none.mean));
    CHECK(none.low == -std::numeric_limits<double>::infinity());

    CHECK_THROWS_AS(isbs::paired_mean_difference(a, one_b, 0.95), std::invalid_argument);
}

TEST_CASE("paired_mean_difference: simulated coverage for normal differences", "[reports][intervals][coverage]") {
    constexpr std::size_t kPairs = 10;
    SplitMix64 random(0x5eed0004);
    std::vector<double> a(kPairs), b(kPairs);
    int covered = 0;
    for (int e = 0; e < kExperiments; ++e) {
        for (std::size_t i = 0; i < kPairs; ++i) {
            const double common = 100.0 * random.normal();  // shared by both: common random numbers
            a[i] = common + 0.3 + random.normal();
            b[i] = common + 0.5 * random.normal();
        }
        covered += covers(isbs::paired_mean_difference(a, b, kNominal), 0.3) ? 1 : 0;
    }
    CHECK(covered / double{kExperiments} >= kNominal - kAllowance);
}
