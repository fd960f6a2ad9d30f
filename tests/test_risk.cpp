// Risk statistics against known answers: the exceedance curve of a known sample,
// the hazard classification's per-flight-hour conversion, the single-failure check.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "intervals.h"
#include "risk.h"

using namespace isbs;

namespace {

Campaign monte_carlo_campaign() {
    Campaign c;
    c.mode_settings = MonteCarloSettings{};
    c.runway_length_m = 2000;
    c.flight_hours = 2;
    c.confidence = 0.95;
    c.major_factor = 1.5;
    CampaignFault fault;
    fault.kind = FaultKind::servo_leakage;
    fault.name = "servo-leakage";
    fault.probability = 0.1;
    c.faults = {fault};
    c.configurations = {Configuration::isbs};
    return c;
}

constexpr double kTwinStopM = 1000.0;  ///< every faulty run's fault-free twin stops here

/// Runs with stop distances 1001 … 1000 + n (uniform on a grid), the last `faulty` with
/// the fault, whose twins stop at kTwinStopM: their overruns and their stops beyond
/// 1.5 × kTwinStopM are attributable.
Rows uniform_rows(int n, int faulty, double runway_m) {
    Rows rows;
    for (int i = 0; i < n; ++i) {
        Row row{};
        row.run = i;
        row.weight = 1.0;
        row.stop_distance_m = 1000.0 + i + 1;
        row.brake_pressure_median_pa = 6e6;
        row.overrun = row.stop_distance_m > runway_m;
        row.fault_mask = i >= n - faulty ? 1U : 0U;
        row.status = LandingStatus::ok;
        row.twin_source = row.fault_mask ? TwinSource::simulated : TwinSource::self;
        row.twin_stop_distance_m = row.fault_mask ? kTwinStopM : row.stop_distance_m;
        if (row.fault_mask && row.overrun) row.attribution = Attribution::overrun;
        else if (row.fault_mask && row.stop_distance_m > 1.5 * kTwinStopM) row.attribution = Attribution::major;
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

TEST_CASE("the exceedance curve of a known sample is k/n with Clopper-Pearson bands", "[risk]") {
    const Campaign c = monte_carlo_campaign();
    const Rows rows = uniform_rows(1000, 0, c.runway_length_m);
    const auto curve = exceedance_curve(c, campaign_strata(c), rows, 11);
    REQUIRE(curve.size() == 11);  // the runway length, 2000 m, lies on the grid
    for (const auto& point : curve) {
        const double d = point.distance_m;
        // Of the values 1001 … 2000, those above d.
        const double above = std::clamp(2000.0 - std::floor(d), 0.0, 1000.0);
        INFO("d = " << d);
        CHECK(point.exceedance.probability == Approx(above / 1000.0));
        const Interval ci = clopper_pearson(point.exceedance.events, 1000, 0.95);
        CHECK(point.exceedance.ci_low == ci.low);
        CHECK(point.exceedance.ci_high == ci.high);
    }
    CHECK(curve.back().exceedance.probability == 0.0);
    CHECK(curve.back().exceedance.ci_high > 0.0);  // valid with zero events
}

TEST_CASE("the hazard classes convert per landing to per flight hour with the campaign's hours", "[risk]") {
    Campaign c = monte_carlo_campaign();
    c.runway_length_m = 1900;  // runs 901 … 1000 overrun
    const Rows rows = uniform_rows(1000, 200, c.runway_length_m);  // the last 200 have the fault
    const auto hazards = hazard_classification(c, campaign_strata(c), rows, Configuration::isbs);
    REQUIRE(hazards.size() == 2);
    const HazardClass& catastrophic = hazards[0];
    CHECK(catastrophic.name == "catastrophic");
    CHECK(catastrophic.per_landing.events == 100);  // attributable overruns, all in faulty landings
    CHECK(catastrophic.per_landing.probability == Approx(0.1));
    CHECK(catastrophic.per_flight_hour == Approx(0.05));
    CHECK(catastrophic.upper_per_flight_hour == Approx(clopper_pearson(100, 1000, 0.95).high / 2));
    CHECK_FALSE(catastrophic.holds);
    const HazardClass& major = hazards[1];
    // Faulty landings beyond 1.5 × their twins' 1000 m but on the runway: 1801 … 1900.
    CHECK(major.per_landing.events == 100);
    CHECK(major.band_per_flight_hour == 1e-5);
}

TEST_CASE("the single-failure check compares the worst stop with twice the fault-free distance", "[risk]") {
    Campaign c = monte_carlo_campaign();
    Rows rows = uniform_rows(100, 10, c.runway_length_m);
    auto checks = single_failure_checks(c, rows, 1050.0);
    REQUIRE(checks.size() == 1);
    CHECK(checks[0].runs == 10);
    CHECK(checks[0].worst_stop_distance_m == 1100.0);
    CHECK(checks[0].worst_ratio == Approx(1100.0 / kTwinStopM));  // against its twin
    CHECK(checks[0].holds);
    for (Row& row : rows) row.twin_stop_distance_m = std::nan("");  // twins not known: the fault-free median
    checks = single_failure_checks(c, rows, 1050.0);
    CHECK(checks[0].worst_ratio == Approx(1100.0 / 1050.0));
    rows.back().stop_distance_m = 2200.0;
    checks = single_failure_checks(c, rows, 1050.0);
    CHECK_FALSE(checks[0].holds);
}
