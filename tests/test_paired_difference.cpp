// The paired stop-distance difference estimates the mean over the landings a campaign
// stands for: weighted by stratum in stratified mode and by likelihood ratio in
// importance mode (it once averaged the rows as they came, so a campaign forcing rare
// faults into their own strata reported their difference as the fleet's).

#include <catch2/catch.hpp>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_test_support.h"
#include "paired_difference.h"

using namespace isbs;

namespace {

/// Rows of configuration a and b in `stratum` whose differences a − b are `differences`.
void add_pairs(Rows& a, Rows& b, int stratum, std::initializer_list<double> differences, double weight = 1.0) {
    for (const double d : differences) {
        Row row{};
        row.stratum = stratum;
        row.run = static_cast<long>(a.size());
        row.weight = weight;
        row.stop_distance_m = 1000.0 + d;
        a.push_back(row);
        row.stop_distance_m = 1000.0;
        b.push_back(row);
    }
}

}  // namespace

TEST_CASE("paired difference, stratified: the stratum-weighted mean with a Satterthwaite t-interval",
          "[statistics][comparison]") {
    Campaign campaign;
    campaign.mode_settings = StratifiedSettings{};
    campaign.confidence = 0.95;
    const std::vector<Stratum> strata = {{{}, 0.9, "no-fault", false, 0}, {{0}, 0.1, "a", false, 1}};
    Rows a, b;
    add_pairs(a, b, 0, {1, 2, 3});  // mean 2, s² = 1, n = 3
    add_pairs(a, b, 1, {10, 14});   // mean 12, s² = 8, n = 2
    const MeanInterval d = paired_stop_distance_difference(campaign, strata, a, b);
    CHECK(d.mean == Approx(0.9 * 2 + 0.1 * 12));  // 3, where the rows' own mean is 6
    const double variance = 0.81 * 1 / 3 + 0.01 * 8 / 2;  // Σ (W_s/ΣW)² s_s²/n_s = 0.31
    const double df = variance * variance / (0.27 * 0.27 / 2 + 0.04 * 0.04 / 1);
    const boost::math::students_t_distribution<double> t_df(df);
    const double t = boost::math::quantile(boost::math::complement(t_df, 0.025));
    CHECK(d.high - d.mean == Approx(t * std::sqrt(variance)));
    CHECK(d.mean - d.low == Approx(t * std::sqrt(variance)));
    CHECK(d.n == 5);

    SECTION("a stratum of positive weight with one run leaves the spread unknown: NaN bounds") {
        Rows a1 = a, b1 = b;
        a1.pop_back();
        b1.pop_back();  // stratum 1 keeps one run
        const MeanInterval one = paired_stop_distance_difference(campaign, strata, a1, b1);
        CHECK(one.mean == Approx(0.9 * 2 + 0.1 * 10));
        CHECK(std::isnan(one.low));
        CHECK(std::isnan(one.high));
    }
}

TEST_CASE("paired difference, importance: the self-normalised mean with its delta-method interval",
          "[statistics][comparison]") {
    Campaign campaign;
    campaign.mode_settings = ImportanceSettings{};
    campaign.confidence = 0.95;
    Rows a, b;
    add_pairs(a, b, 0, {1}, 2.0);
    add_pairs(a, b, 0, {4, 7}, 1.0);
    const MeanInterval d = paired_stop_distance_difference(campaign, {}, a, b);
    CHECK(d.mean == Approx(13.0 / 4));
    const double se = std::sqrt(4 * 2.25 * 2.25 + 0.75 * 0.75 + 3.75 * 3.75) / 4;
    const double z = boost::math::quantile(boost::math::complement(boost::math::normal_distribution<double>(), 0.025));
    CHECK(d.high - d.mean == Approx(z * se));
}

TEST_CASE("paired difference, plain sampling: fewer than two pairs give no interval", "[statistics][comparison]") {
    Campaign campaign;
    campaign.confidence = 0.95;
    Rows a, b;
    add_pairs(a, b, 0, {5});
    const MeanInterval d = paired_stop_distance_difference(campaign, {}, a, b);
    CHECK(d.mean == 5.0);
    CHECK(std::isnan(d.low));
}

TEST_CASE("paired difference of a stratified campaign: the fleet's mean, not the forced faults'",
          "[campaign][comparison]") {
    // tests/campaigns/attribution.toml forces each fault into its own stratum: the rows'
    // own mean difference of isbs and isbs+central is about 133 m (the sheared-pump
    // strata), the mean over landings, where faults occur at 1e-4 and 1e-3, under 1 m.
    const std::string out = isbs::test::make_temp_dir();
    const auto run = isbs::test::run_isbs("run " + isbs::test::test_campaign("attribution.toml") + " --out " + out);
    REQUIRE(run.exit_code <= 1);
    const auto summary = nlohmann::json::parse(isbs::test::read_text(out + "/summary.json"));
    const auto& d = summary["comparisons"][0]["stop_distance_difference_m"];
    CHECK(std::abs(d["mean"].get<double>()) < 1.0);
    CHECK(d["ci_low"].get<double>() <= d["mean"].get<double>());
    CHECK(d["mean"].get<double>() <= d["ci_high"].get<double>());
    CHECK(d["pairs"] == 280);
    // What the central line buys given each stratum's faults: nothing without a fault, a
    // sheared pump's stop.
    const auto& strata = summary["comparisons"][0]["strata"];
    REQUIRE(strata.size() == 7);
    CHECK(strata[0]["stratum"] == "no-fault");
    CHECK(strata[0]["stop_distance_difference_m"]["mean"] == 0.0);
    CHECK(strata[1]["stratum"] == "pump-shaft-shear");
    CHECK(strata[1]["stop_distance_difference_m"]["ci_low"].get<double>() > 100.0);
    CHECK(strata[1]["stop_distance_difference_m"]["pairs"] == 40);
    CHECK(isbs::test::read_text(out + "/report.html").find("given each stratum's faults") != std::string::npos);
}
