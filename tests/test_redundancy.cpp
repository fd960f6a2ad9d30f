// docs/faults.md, "Redundancy configurations": what the backup sources do after a pump shaft shear, and the
// supply-pressure monitor.

#include <catch2/catch.hpp>

#include "fault_test_support.h"
#include "supply_monitor.h"

using namespace isbs;
using isbs::test::run_paper_sim;

namespace {
double fault_free_distance_m() {
    static const double distance = run_paper_sim({}).landing.stop_distance_m;
    return distance;
}
}  // namespace

TEST_CASE("pump-shaft-shear at 10 s: the ISBS alone does not stop within t_max", "[faults][redundancy]") {
    const RunOutcome outcome = run_paper_sim({"pump-shaft-shear@10"}, "isbs", "", 120);
    CHECK_FALSE(outcome.landing.stopped);
    CHECK(outcome.landing.status == LandingStatus::not_stopped);
    // The brake is lost about 2 s after the shear, once the pilot leak has drained the accumulator.
    REQUIRE(outcome.monitor_trip_time_s.has_value());
    CHECK(*outcome.monitor_trip_time_s > 10.5);
    CHECK(*outcome.monitor_trip_time_s < 14.0);
}

TEST_CASE("pump-shaft-shear at 10 s: backup motor and central fallback stop within a few metres of fault-free",
          "[faults][redundancy]") {
    for (const char* configuration : {"isbs+backup-motor", "isbs+central"}) {
        INFO(configuration);
        const RunOutcome outcome = run_paper_sim({"pump-shaft-shear@10"}, configuration);
        REQUIRE(outcome.landing.stopped);
        CHECK(outcome.landing.stop_distance_m == Approx(fault_free_distance_m()).margin(5.0));
        CHECK(outcome.monitor_trip_time_s.has_value());
    }
}

TEST_CASE("a lost central system or a failed backup motor leaves the fallback useless", "[faults][redundancy]") {
    const RunOutcome isbs_alone = run_paper_sim({"pump-shaft-shear@10"});
    const RunOutcome no_central =
        run_paper_sim({"pump-shaft-shear@10", "central-hydraulic-loss"}, "isbs+central");
    const RunOutcome no_motor = run_paper_sim({"pump-shaft-shear@10", "backup-motor-fail"}, "isbs+backup-motor");
    for (const RunOutcome* outcome : {&no_central, &no_motor}) {
        CHECK(outcome->landing.stop_distance_m > fault_free_distance_m() + 1000);
        CHECK(outcome->landing.stop_distance_m == Approx(isbs_alone.landing.stop_distance_m).epsilon(1e-3));
    }
}

TEST_CASE("the aux motor keeps the supply pressure up at low speed", "[faults][redundancy]") {
    const RunOutcome plain = run_paper_sim({});
    const RunOutcome aux = run_paper_sim({}, "isbs+aux-motor");
    REQUIRE(aux.landing.stopped);
    CHECK(aux.landing.supply_pressure_at_stop_pa > plain.landing.supply_pressure_at_stop_pa + 5e6);
    CHECK(aux.landing.stop_distance_m == Approx(plain.landing.stop_distance_m).margin(1.0));
    CHECK_FALSE(aux.monitor_trip_time_s.has_value());
}

TEST_CASE("the aux motor runs on its own path: it still feeds the supply after a shaft shear", "[faults][redundancy]") {
    const RunOutcome plain = run_paper_sim({"pump-shaft-shear@25"});
    const RunOutcome aux = run_paper_sim({"pump-shaft-shear@25"}, "isbs+aux-motor");
    CHECK(aux.landing.supply_pressure_at_stop_pa > plain.landing.supply_pressure_at_stop_pa);
}

TEST_CASE("the monitor never trips in a fault-free paper-sim landing, in any configuration, nor on a wet runway",
          "[faults][monitor]") {
    for (const char* configuration : {"isbs", "isbs+aux-motor", "isbs+backup-motor", "isbs+central"}) {
        INFO(configuration);
        CHECK_FALSE(run_paper_sim({}, configuration).monitor_trip_time_s.has_value());
        CHECK_FALSE(run_paper_sim({}, configuration, "wet").monitor_trip_time_s.has_value());
    }
}

TEST_CASE("the monitor trips once, t_detect after the supply pressure stays below p_low while armed",
          "[faults][monitor]") {
    const Parameters p = load_scenario("paper-sim").parameters;
    SupplyMonitor monitor(p.monitor);
    const double dt = p.controller.period_s;
    double t = 0;
    for (; t < 2.0; t += dt) monitor.update(t, 20e6, 60.0, true);  // braking from t = 0, healthy
    CHECK_FALSE(monitor.trip_time_s().has_value());
    const double low_from = t;
    for (; t < low_from + 0.2; t += dt) monitor.update(t, 5e6, 60.0, true);
    REQUIRE(monitor.trip_time_s().has_value());
    CHECK(*monitor.trip_time_s() == Approx(low_from + p.monitor.detect_time_s).margin(1.01 * dt));
    const double first_trip = *monitor.trip_time_s();
    for (; t < 5.0; t += dt) monitor.update(t, 1e6, 60.0, true);
    CHECK(*monitor.trip_time_s() == first_trip);
}

TEST_CASE("the monitor is not armed before t_arm after braking, nor below v_min", "[faults][monitor]") {
    const Parameters p = load_scenario("paper-sim").parameters;
    const double dt = p.controller.period_s;
    SupplyMonitor early(p.monitor);
    for (double t = 0; t < 0.9; t += dt) early.update(t, 1e6, 60.0, true);
    CHECK_FALSE(early.trip_time_s().has_value());
    SupplyMonitor slow(p.monitor);
    for (double t = 0; t < 5.0; t += dt) slow.update(t, t < 1.0 ? 20e6 : 1e6, 7.9, true);
    CHECK_FALSE(slow.trip_time_s().has_value());
    SupplyMonitor not_braking(p.monitor);
    for (double t = 0; t < 5.0; t += dt) not_braking.update(t, 1e6, 60.0, false);
    CHECK_FALSE(not_braking.trip_time_s().has_value());
    SupplyMonitor interrupted(p.monitor);  // low readings must be consecutive
    for (double t = 0; t < 5.0; t += dt)
        interrupted.update(t, (static_cast<long>(t / dt + 0.5) % 10 == 0) ? 20e6 : 1e6, 60.0, true);
    CHECK_FALSE(interrupted.trip_time_s().has_value());
}
