// The failure risk is the risk the faults cause (docs/statistics.md, "Performance risk and
// failure risk"): known answers for attributable overruns against each run's
// fault-free twin, structural zeros, and the importance-mode bound.

#include <catch2/catch.hpp>

#include "campaign_file.h"
#include "campaign_test_support.h"
#include "fault_spec.h"
#include "run.h"

using namespace isbs;
using isbs::test::run_in_process;

namespace {

Campaign campaign_from(const std::string& text) { return parse_campaign(text, "attribution-test.toml"); }

const ConfigurationStatistics& only_configuration(const isbs::test::CampaignRun& run) {
    REQUIRE(run.statistics.configurations.size() == 1);
    return run.statistics.configurations.front();
}

/// Does a dry-runway landing of `campaign`'s scenario overrun with the pump shaft sheared at `onset_s`?
bool shear_overruns(const Campaign& campaign, double onset_s) {
    RunSpec spec;
    spec.plant = campaign.scenario.parameters;
    spec.runway = "dry";
    FaultSpec shear = default_fault(FaultKind::pump_shaft_shear);
    shear.onset_s = onset_s;
    spec.faults = {shear};
    const Parameters& nominal = campaign.scenario.parameters;
    LandingWorkspace workspace;
    const RunOutcome outcome =
        simulate_run(spec, design_controller(nominal), integrator_settings(nominal), workspace);
    return !outcome.landing.stopped || outcome.landing.stop_distance_m > campaign.runway_length_m;
}

}  // namespace

TEST_CASE("a fault inert in the configuration causes nothing, even where every landing overruns", "[attribution]") {
    // central-hydraulic-loss on isbs (no central line) on ice: every landing overruns, with or without it.
    for (const char* mode : {"stratified", "monte-carlo", "importance"}) {
        INFO("mode " << mode);
        const Campaign campaign = campaign_from(std::string(R"(
[campaign]
name = "inert"
configurations = ["isbs"]
runs = 30
seed = 7
runway_length_m = 2000
mode = ")") + mode + R"("
[set]
"run.t_max" = 200
[inputs]
runway = { categorical = { icy = 1.0 } }
[[faults]]
id = "central-hydraulic-loss"
probability = 0.001
)");
        const auto run = run_in_process(campaign, 2);
        const ConfigurationStatistics& s = only_configuration(run);
        CHECK(s.overrun.events == s.runs);                 // every landing overran
        CHECK(s.failure_overrun.events == 0);
        CHECK(s.failure_overrun.probability == 0.0);
        CHECK(s.failure_overrun.ci_high == 0.0);           // exactly: a structural zero
        CHECK(s.cut_sets.cut_set_count == 0);
        CHECK(s.twins.simulated == 0);                     // an inert fault's run is its own twin
        CHECK(s.hazards[0].per_landing.ci_high == 0.0);
        if (std::string(mode) != "monte-carlo") {          // P(overrun, fault) = P(fault) · 1
            CHECK(s.overrun_with_faults.probability == Approx(0.001).epsilon(1e-9));
        }
    }
}

TEST_CASE("a shear is attributable exactly when the same landing without it would have stopped", "[attribution]") {
    // Dry (0.7) or snow (0.3) on 2,000 m: fault-free, dry stops (≈ 1,300 m) and snow overruns.
    // A shear at onset t overruns on dry when t < t*; so P(attributable) = 0.7 · P(onset < t*) · p.
    const Campaign campaign = campaign_from(R"(
[campaign]
name = "shear"
configurations = ["isbs"]
runs = 300
seed = 11
runway_length_m = 2000
mode = "stratified"
max_order = 1
[set]
"run.t_max" = 200
[inputs]
runway = { categorical = { dry = 0.7, snow = 0.3 } }
[[faults]]
id = "pump-shaft-shear"
probability = 1e-3
onset_s = { uniform = { min = 0, max = 30 } }
)");
    REQUIRE(shear_overruns(campaign, 0.0));
    REQUIRE_FALSE(shear_overruns(campaign, 30.0));
    double early = 0.0, late = 30.0;  // bisection on the onset: early overruns, late stops
    while (late - early > 1e-3) {
        const double mid = 0.5 * (early + late);
        (shear_overruns(campaign, mid) ? early : late) = mid;
    }
    const double threshold_s = 0.5 * (early + late);
    INFO("onset threshold " << threshold_s << " s");
    REQUIRE(threshold_s > 1.0);
    REQUIRE(threshold_s < 29.0);
    const double expected = 0.7 * (threshold_s / 30.0) * 1e-3;

    const auto run = run_in_process(campaign, 2);
    const ConfigurationStatistics& s = only_configuration(run);
    CHECK(s.failure_overrun.ci_low <= expected);
    CHECK(s.failure_overrun.ci_high >= expected);
    CHECK(s.failure_overrun.probability == Approx(expected).epsilon(0.25));
    // The joint count also has every snow landing: far above the failure risk.
    CHECK(s.overrun_with_faults.probability > s.failure_overrun.probability + 0.25e-3);
    CHECK(s.twins.simulated == 0);  // stratified: the twins are the no-fault stratum's runs
    REQUIRE(s.cut_sets.cut_set_count == 1);
    CHECK(s.cut_sets.combinations[0].label == "pump-shaft-shear");
    CHECK(s.cut_sets.estimate == Approx(s.failure_overrun.probability).epsilon(1e-12));
    CHECK(s.cut_sets.upper == Approx(s.failure_overrun.ci_high).epsilon(1e-12));
}

TEST_CASE("importance sampling bounds a single always-overrunning fault within twice its probability",
          "[attribution]") {
    // A shut-off valve stuck closed: no brake at all, every landing with it overruns.
    const Campaign campaign = campaign_from(R"(
[campaign]
name = "importance"
configurations = ["isbs"]
runs = 200
seed = 5
runway_length_m = 2000
mode = "importance"
bias = 1000
[set]
"run.t_max" = 200
[[faults]]
id = "shutoff-stuck-closed"
probability = 1e-4
)");
    const auto run = run_in_process(campaign, 2);
    const ConfigurationStatistics& s = only_configuration(run);
    REQUIRE(s.failure_overrun.events > 0);
    CHECK(s.failure_overrun.probability == Approx(1e-4).epsilon(1e-9));
    CHECK(s.failure_overrun.ci_high >= 1e-4);
    CHECK(s.failure_overrun.ci_high <= 2e-4);
    CHECK(s.twins.simulated == s.failure_overrun.events);  // each overrun's twin simulated, and stopped
    CHECK(s.overrun.events == s.failure_overrun.events);
}
