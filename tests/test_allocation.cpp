// Run allocation (campaigns/allocation.h), the record layout with runs per stratum,
// and structural zeros: strata whose faults are inert in a configuration reuse the
// landings of the stratum without them (docs/faults.md, "Strata").

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <queue>

#include "allocation.h"
#include "campaign_plan.h"
#include "campaign_test_support.h"
#include "checkpoint.h"
#include "runs_csv.h"
#include "coverage_support.h"
#include "intervals.h"
#include "record_layout.h"

using namespace isbs;
using isbs::test::test_campaign;

namespace {

Campaign certification_with_target(double per_landing) {
    Campaign c = load_campaign(std::string(ISBS_SOURCE_DIR) + "/campaigns/certification-target.toml");
    c.target->upper = per_landing;
    c.target->per = CriterionPer::landing;
    apply_allocation(c);
    return c;
}

/// The strata where the failure risk can occur in `configuration` (a fault acting there).
std::vector<std::size_t> in_scope(const Campaign& c, const std::vector<Stratum>& strata, Configuration configuration) {
    std::vector<std::size_t> scope;
    for (std::size_t s = 0; s < strata.size(); ++s)
        if ((strata[s].mask & acting_faults(c, configuration)) != 0) scope.push_back(s);
    return scope;
}

/// The discrete optimum found independently: from one run each, one run at a time to
/// the stratum whose zero-event Clopper–Pearson bound w (1 − (α/2m)^{1/n}) drops most,
/// until Σ + residual ≤ target. Exact where U is convex (n ≥ |ln(α/2m)|/2); the
/// lightest strata sit below, where neither method is exactly optimal, so the two may
/// differ a little either way.
long greedy_optimum(const Campaign& c, const std::vector<Stratum>& strata, Configuration configuration) {
    const std::vector<std::size_t> scope = in_scope(c, strata, configuration);
    const double alpha_share = (1 - c.confidence) / static_cast<double>(scope.size());
    const auto term = [&](std::size_t s, long n) {
        return strata[s].weight * (1 - std::pow(alpha_share / 2, 1.0 / static_cast<double>(n)));
    };
    std::vector<long> runs(scope.size(), c.min_runs);
    double bound = residual_mass(c, acting_faults(c, configuration));
    for (std::size_t j = 0; j < scope.size(); ++j) bound += term(scope[j], runs[j]);
    using Gain = std::pair<double, std::size_t>;
    std::priority_queue<Gain> gains;
    for (std::size_t j = 0; j < scope.size(); ++j) gains.emplace(term(scope[j], runs[j]) - term(scope[j], runs[j] + 1), j);
    while (bound > isbs::target_per_landing(c)) {
        const auto [gain, j] = gains.top();
        gains.pop();
        bound -= gain;
        ++runs[j];
        gains.emplace(term(scope[j], runs[j]) - term(scope[j], runs[j] + 1), j);
    }
    return std::accumulate(runs.begin(), runs.end(), 0L);
}

}  // namespace

TEST_CASE("target allocation: the zero-event bound meets the target at within 1 % of the optimal runs",
          "[campaigns][allocation]") {
    for (const double target : {1e-5, 3e-6, 1e-6}) {
        const Campaign c = certification_with_target(target);
        const std::vector<Stratum> strata = campaign_strata(c);
        const Configuration configuration = c.target->configurations.front();
        long allocated = 0;
        for (const std::size_t s : in_scope(c, strata, configuration)) allocated += c.stratum_runs[s];
        const long optimum = greedy_optimum(c, strata, configuration);
        INFO("target " << target << ": allocated " << allocated << " runs in scope, greedy optimum " << optimum);
        CHECK(std::abs(static_cast<double>(allocated - optimum)) <= 0.01 * static_cast<double>(optimum));
        // The bound the campaign's statistics will show with no event (the report's own estimator).
        const CampaignPlan plan = plan_campaign(c);
        for (const ConfigurationPlan& p : plan.configurations)
            if (p.configuration == configuration) CHECK(p.zero_event_upper_per_landing <= target);
    }
}

TEST_CASE("target allocation: twins and reused strata always have their runs", "[campaigns][allocation]") {
    const Campaign c = certification_with_target(1e-6);
    const std::vector<Stratum> strata = campaign_strata(c);
    CHECK(c.runs == c.stratum_runs.front());  // the no-fault stratum holds every run's twin
    for (std::size_t s = 0; s < strata.size(); ++s) {
        CHECK(c.stratum_runs[s] >= c.min_runs);
        CHECK(c.stratum_runs[s] <= c.stratum_runs.front());
        for (const Configuration configuration : c.configurations) {
            const auto source = static_cast<std::size_t>(source_strata(c, strata, configuration)[s]);
            CHECK(c.stratum_runs[source] >= c.stratum_runs[s]);
        }
    }
    // n_s grows like √w_s: the single faults of 1e-4 get about √(1e-4 / 1e-6) = 10× the runs of 1e-6 ones.
    const auto runs_of = [&](const std::string& label) {
        for (std::size_t s = 0; s < strata.size(); ++s)
            if (strata[s].label == label) return static_cast<double>(c.stratum_runs[s]);
        FAIL("no stratum " << label);
        return 0.0;
    };
    CHECK(runs_of("servo-leakage") / runs_of("relief-stuck-open") == Approx(10).epsilon(0.1));
}

TEST_CASE("target allocation: equal runs for the same target cost at least 5x the landings",
          "[campaigns][allocation]") {
    const Campaign c = load_campaign(std::string(ISBS_SOURCE_DIR) + "/campaigns/certification-target.toml");
    const CampaignPlan plan = plan_campaign(c);
    for (const ConfigurationPlan& p : plan.configurations) {
        if (std::find(c.target->configurations.begin(), c.target->configurations.end(), p.configuration) ==
            c.target->configurations.end())
            continue;
        INFO(configuration_info(p.configuration).id << ": " << p.landings << " landings, equal " << p.equal_landings);
        CHECK(p.zero_event_upper_per_flight_hour <= 1e-9);
        CHECK(p.equal_landings >= 5 * p.landings);
    }
}

TEST_CASE("target allocation: the Bonferroni interval covers at >= 95 % at the allocated runs",
          "[campaigns][allocation][coverage]") {
    // The allocation of the small test campaign, with true conditional probabilities
    // from none to often, so that every stratum sees 0, a few or many events.
    const Campaign c = load_campaign(test_campaign("target-allocation.toml"));
    const std::vector<Stratum> strata = campaign_strata(c);
    const std::vector<std::size_t> scope = in_scope(c, strata, Configuration::central);
    isbs::test::SplitMix64 random(2026);
    int covered = 0;
    for (int e = 0; e < isbs::test::kExperiments; ++e) {
        std::vector<StratumCount> counts;
        double truth = 0;
        for (std::size_t j = 0; j < scope.size(); ++j) {
            const double p = j % 3 == 0 ? 0.0 : j % 3 == 1 ? 0.05 : 0.4;
            const long n = c.stratum_runs[scope[j]];
            counts.push_back({strata[scope[j]].weight, random.binomial(n, p), n});
            truth += strata[scope[j]].weight * p;
        }
        const StratifiedEstimate estimate = stratified_estimate(counts, 0.0, c.confidence);
        covered += estimate.low <= truth && truth <= estimate.high ? 1 : 0;
    }
    const double coverage = static_cast<double>(covered) / isbs::test::kExperiments;
    INFO("coverage " << coverage);
    CHECK(coverage >= isbs::test::kNominal - isbs::test::kAllowance);
}

TEST_CASE("record layout: runs per stratum, slots in order, progress units in proportion", "[campaigns][layout]") {
    const Campaign c = load_campaign(test_campaign("target-allocation.toml"));
    const RecordLayout layout(c);
    std::size_t expected = 0;
    for (int s = 0; s < layout.strata(); ++s)
        for (long run = 0; run < layout.runs(s); ++run) {
            CHECK(layout.item(s, run) == expected);
            CHECK(layout.item_position(expected) == std::pair<int, long>{s, run});
            for (int configuration = 0; configuration < 2; ++configuration)
                CHECK(layout.slot(s, run, configuration) == expected * 2 + static_cast<std::size_t>(configuration));
            ++expected;
        }
    CHECK(layout.items() == expected);
    CHECK(layout.units() == c.stratum_runs.front());
    for (int s = 0; s < layout.strata(); ++s) {
        CHECK(layout.runs_within(s, 0) == 0);
        CHECK(layout.runs_within(s, layout.units()) == layout.runs(s));
        for (long u = 1; u <= layout.units(); ++u) CHECK(layout.runs_within(s, u) >= layout.runs_within(s, u - 1));
    }
}

TEST_CASE("structural zeros: inert strata are not simulated and equal what simulating them gives",
          "[campaigns][allocation][inert]") {
    for (const char* file : {"target-allocation.toml", "stratified.toml"}) {
        const Campaign c = load_campaign(test_campaign(file));
        const CampaignPlan plan = plan_campaign(c);
        const auto run = [&](bool reuse, int threads) {
            const std::string path = isbs::test::make_temp_dir() + "/checkpoint.bin";
            Checkpoint checkpoint(path, RecordCodec(c), false);
            EngineOptions options;
            options.threads = threads;
            options.reuse_inert = reuse;
            options.block_runs = 4;  // several blocks: sources in earlier blocks
            const EngineResult result = run_campaign(c, checkpoint, options);
            std::ostringstream csv;
            const std::vector<Rows> rows = write_runs_csv(csv, c, checkpoint, result.runs_done);
            return std::tuple{result.landings, csv.str(), campaign_statistics(c, rows, result.runs_done)};
        };
        const auto [reused_landings, reused_csv, reused] = run(true, 2);
        const auto [all_landings, all_csv, simulated] = run(false, 1);
        INFO(file);
        CHECK(reused_landings == plan.landings_total);
        long every = 0;
        for (const long n : c.stratum_runs) every += n * static_cast<long>(c.configurations.size());
        CHECK(all_landings == every);
        CHECK(reused_landings < all_landings);
        CHECK(reused_csv == all_csv);  // the same bytes, run by run
        for (std::size_t k = 0; k < c.configurations.size(); ++k) {
            const ConfigurationStatistics& a = reused.configurations[k];
            const ConfigurationStatistics& b = simulated.configurations[k];
            CHECK(a.failure_overrun.ci_high == b.failure_overrun.ci_high);
            CHECK(a.stop_distance_m.p99 == b.stop_distance_m.p99);
            for (std::size_t s = 0; s < a.strata.size(); ++s) {
                if (!a.strata[s].inert()) continue;
                // Exactly 0 attributable events, with an upper bound of exactly 0.
                CHECK(a.strata[s].attributable_overruns == 0);
                CHECK(a.strata[s].attributable_conditional.ci_high == 0.0);
                CHECK(plan.strata[s].inert_in.size() >= 1);
            }
        }
    }
}
