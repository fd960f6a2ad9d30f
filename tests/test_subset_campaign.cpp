// mode = "subset" end to end: the outcome is the same bits at 1 and 2 threads, its
// estimate agrees with plain Monte Carlo where that is affordable (P ≈ 1e-2), and
// `isbs run` writes summary.json, report.html and junit.xml with the subset fields.

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_test_support.h"
#include "subset_campaign.h"
#include "subset_statistics.h"

namespace {

using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

/// The subset test campaign as a plain monte-carlo campaign of `runs` on the same inputs.
isbs::Campaign plain_campaign(long runs) {
    std::string text = read_text(test_campaign("subset.toml"));
    text = std::regex_replace(text, std::regex("mode = \"subset\"\nsamples_per_level = 400\nlevel_probability = 0.1"),
                              "runs = " + std::to_string(runs));
    text = text.substr(0, text.find("[[criteria]]"));
    return isbs::parse_campaign(text, test_campaign("subset.toml"));
}

}  // namespace

TEST_CASE("subset campaign: the same outcome at 1 and 2 threads and at every lane width", "[subset][campaign]") {
    const isbs::Campaign campaign = isbs::load_campaign(test_campaign("subset.toml"));
    const auto one = isbs::run_subset_campaign(campaign, {.threads = 1, .lane_width = 1});
    const auto two = isbs::run_subset_campaign(campaign, {.threads = 2, .lane_width = 0});
    REQUIRE(one.size() == 1);
    REQUIRE(one[0].run.evaluations == two[0].run.evaluations);
    REQUIRE(one[0].run.levels.size() == two[0].run.levels.size());
    for (std::size_t level = 0; level < one[0].run.levels.size(); ++level) {
        CHECK(one[0].run.levels[level].threshold == two[0].run.levels[level].threshold);
        CHECK(one[0].run.levels[level].responses == two[0].run.levels[level].responses);
    }
}

TEST_CASE("subset campaign: the estimate agrees with plain Monte Carlo at P about 1e-2", "[subset][campaign]") {
    const isbs::Campaign campaign = isbs::load_campaign(test_campaign("subset.toml"));
    const isbs::SubsetEstimate subset =
        *isbs::subset_campaign_statistics(campaign, isbs::run_subset_campaign(campaign, {.threads = 2}))
             .configurations[0]
             .subset;
    REQUIRE(subset.finished);
    const isbs::test::CampaignRun plain = isbs::test::run_in_process(plain_campaign(3000), 2);
    const isbs::ProbabilityEstimate& mc = plain.statistics.configurations[0].performance_overrun;
    INFO("subset " << subset.probability << " (CoV " << subset.cov << "), plain " << mc.probability << " of "
                   << mc.trials);
    REQUIRE(mc.events >= 10);  // the check needs a plain estimate with a CoV of its own
    CHECK(subset.probability > 2e-3);
    CHECK(subset.probability < 5e-2);
    const double mc_sd = std::sqrt(mc.probability * (1 - mc.probability) / static_cast<double>(mc.trials));
    const double subset_sd = subset.probability * subset.cov;
    CHECK(std::abs(subset.probability - mc.probability) <= 3 * std::hypot(subset_sd, mc_sd));
}

TEST_CASE("subset campaign: isbs run writes the subset summary, report and verdict", "[subset][cli]") {
    const std::string out = isbs::test::make_temp_dir();
    const auto run = run_isbs("run " + test_campaign("subset.toml") + " --out " + out + " --threads 2");
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(run.err.find("plan: subset simulation in 1 configuration") != std::string::npos);
    const auto summary = nlohmann::json::parse(read_text(out + "/summary.json"));
    CHECK(summary["campaign"]["mode"] == "subset");
    const auto& subset = summary["configurations"]["isbs"]["subset"];
    for (const char* key : {"probability", "cov", "levels", "thresholds_m", "landings", "level_probabilities",
                            "level_covs", "finished", "numerical_failures", "plain_sampling_landings_for_same_cov"})
        CHECK(subset.contains(key));
    CHECK(subset["thresholds_m"].size() == subset["levels"].get<std::size_t>());
    CHECK(subset["thresholds_m"].back() == 1740.0);
    CHECK(summary["criteria"][0]["cov"] == subset["cov"]);
    CHECK(summary["all_criteria_hold"] == true);
    const std::string report = read_text(out + "/report.html");
    CHECK(report.find("id=subset") != std::string::npos);
    CHECK(report.find("not a confidence bound") != std::string::npos);
    CHECK(read_text(out + "/junit.xml").find("is an estimate with CoV") != std::string::npos);

    SECTION("the same summary at 1 thread, but for the provenance") {
        const std::string out1 = isbs::test::make_temp_dir();
        REQUIRE(run_isbs("run " + test_campaign("subset.toml") + " --out " + out1 + " --threads 1").exit_code == 0);
        auto one = nlohmann::json::parse(read_text(out1 + "/summary.json"));
        auto two = summary;
        one.erase("provenance");
        two.erase("provenance");
        CHECK(one.dump() == two.dump());
    }
    SECTION("records-only options are refused") {
        for (const char* option : {"--resume", "--shard 1/2"}) {
            const auto refused = run_isbs("run " + test_campaign("subset.toml") + " --out " + out + "/x " + option);
            CHECK(refused.exit_code == 2);
            CHECK(refused.err.find("not for mode = \"subset\"") != std::string::npos);
        }
        const auto replay = run_isbs("replay " + test_campaign("subset.toml") + " --run 0");
        CHECK(replay.exit_code == 2);
    }
    SECTION("isbs plan states the adaptive cost") {
        const auto plan = run_isbs("plan " + test_campaign("subset.toml"));
        CHECK(plan.exit_code == 0);
        CHECK(plan.out.find("400 landings at level 0, at most 360 at each further level") != std::string::npos);
    }
}
