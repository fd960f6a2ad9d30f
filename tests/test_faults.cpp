// Every fault and runway condition acts on the plant in the right direction and by
// a plausible amount (docs/faults.md: the catalogue and the runway conditions), from its onset tick and not before.

#include <catch2/catch.hpp>

#include "fault_test_support.h"

using namespace isbs;
using isbs::test::run_paper_sim;
using isbs::test::StateRecorder;

namespace {
const LandingResult& fault_free() {
    static const LandingResult result = run_paper_sim({}).landing;
    return result;
}
}  // namespace

TEST_CASE("higher servo leakage lowers the supply pressure at stop", "[faults]") {
    const LandingResult k3 = run_paper_sim({"servo-leakage:k=3"}).landing;
    const LandingResult k6 = run_paper_sim({"servo-leakage:k=6"}).landing;
    CHECK(k3.supply_pressure_at_stop_pa < fault_free().supply_pressure_at_stop_pa - 1e6);
    CHECK(k6.supply_pressure_at_stop_pa < k3.supply_pressure_at_stop_pa);
    CHECK(k6.stop_distance_m > fault_free().stop_distance_m);
}

TEST_CASE("a lost precharge leaves no gas: the supply collapses once the pump slows", "[faults]") {
    const LandingResult partial = run_paper_sim({"accumulator-precharge-loss:f=0.8"}).landing;
    const LandingResult total = run_paper_sim({"accumulator-precharge-loss:f=1"}).landing;
    CHECK(partial.supply_pressure_at_stop_pa < fault_free().supply_pressure_at_stop_pa);
    CHECK(total.supply_pressure_at_stop_pa < 0.3 * fault_free().supply_pressure_at_stop_pa);
    RunSpec spec;
    spec.plant = load_scenario("paper-sim").parameters;
    spec.faults = {parse_fault_spec("accumulator-precharge-loss:f=1")};
    CHECK(prepare_plant(spec).accumulator.precharge_pa == 0.0);
}

TEST_CASE("pump wear lowers the volumetric efficiency and the supply pressure at stop", "[faults]") {
    RunSpec spec;
    spec.plant = load_scenario("paper-sim").parameters;
    spec.faults = {parse_fault_spec("pump-wear:d=0.6")};
    CHECK(prepare_plant(spec).pump.eta_volumetric == Approx(0.92 * 0.4));
    const LandingResult worn = run_paper_sim({"pump-wear:d=0.6"}).landing;
    CHECK(worn.supply_pressure_at_stop_pa < fault_free().supply_pressure_at_stop_pa - 1e6);
    CHECK(worn.accumulator_supply_speed_mps.value_or(0) > fault_free().accumulator_supply_speed_mps.value_or(0));
}

TEST_CASE("a pump shaft shear stops the pump's flow and torque", "[faults]") {
    const LandingResult sheared = run_paper_sim({"pump-shaft-shear@15"}, "isbs", "", 120).landing;
    CHECK_FALSE(sheared.stopped);
    CHECK(sheared.supply_pressure_at_stop_pa < 1e6);
    CHECK(sheared.pump_energy_j < fault_free().pump_energy_j);
    // The metrics see it too: no energy recovered and no torque once the shaft is sheared
    // (they once kept the intact pump law after the shear).
    const LandingResult from_touchdown = run_paper_sim({"pump-shaft-shear@0"}, "isbs", "", 120).landing;
    CHECK(from_touchdown.pump_energy_j == 0.0);
    CHECK(from_touchdown.pump_torque_max_nm == 0.0);
    const LandingResult later = run_paper_sim({"pump-shaft-shear@30"}, "isbs", "", 120).landing;
    CHECK(sheared.pump_energy_j > 0.0);
    CHECK(later.pump_energy_j > sheared.pump_energy_j);
    CHECK(later.pump_energy_j < fault_free().pump_energy_j);
}

TEST_CASE("a stuck-open relief valve drains the supply", "[faults]") {
    const LandingResult stuck = run_paper_sim({"relief-stuck-open@12"}).landing;
    CHECK(stuck.supply_pressure_at_stop_pa < 0.2 * fault_free().supply_pressure_at_stop_pa);
    const LandingResult mild = run_paper_sim({"relief-stuck-open:k_stuck=1e-13@12"}).landing;
    CHECK(mild.supply_pressure_at_stop_pa > stuck.supply_pressure_at_stop_pa);
}

TEST_CASE("a stuck-closed shut-off valve means no brake pressure at all, in every configuration", "[faults]") {
    for (const char* configuration : {"isbs", "isbs+aux-motor", "isbs+backup-motor", "isbs+central"}) {
        INFO(configuration);
        const LandingResult closed = run_paper_sim({"shutoff-stuck-closed"}, configuration).landing;
        CHECK(closed.brake_pressure_max_pa == 0.0);
        CHECK(closed.stop_distance_m > 3 * fault_free().stop_distance_m);
    }
}

TEST_CASE("wheel-speed sensor faults upset the anti-skid", "[faults][sensors]") {
    const LandingResult dropout = run_paper_sim({"wheel-speed-sensor:mode=dropout@10"}).landing;
    CHECK(dropout.stop_distance_m > fault_free().stop_distance_m + 500);  // reads a locked wheel: releases the brake
    const LandingResult stuck = run_paper_sim({"wheel-speed-sensor:mode=stuck@10"}).landing;
    CHECK(stuck.wheel_lock_time_s > 1.0);  // reads a turning wheel: keeps braking into a lock
    const LandingResult scaled = run_paper_sim({"wheel-speed-sensor:mode=scale,value=0.1@10"}).landing;
    CHECK(*scaled.slip_mean > *fault_free().slip_mean + 0.03);  // reads faster: brakes harder
    const LandingResult biased = run_paper_sim({"wheel-speed-sensor:mode=bias,value=-3@10"}).landing;
    CHECK(*biased.slip_mean < *fault_free().slip_mean - 0.01);  // reads slower: brakes softer
}

TEST_CASE("a ground-speed sensor reading high lengthens the stop", "[faults][sensors]") {
    const LandingResult high = run_paper_sim({"ground-speed-sensor:mode=scale,value=0.05"}).landing;
    CHECK(high.stop_distance_m > fault_free().stop_distance_m + 30);
    // The controller holds its sensed slip at 0.15, so the true slip is 1 − 0.85 × 1.05.
    CHECK(*high.slip_mean == Approx(1 - 0.85 * 1.05).margin(0.005));
    const LandingResult low = run_paper_sim({"ground-speed-sensor:mode=bias,value=-5"}).landing;
    CHECK(*low.brake_start_time_s < *fault_free().brake_start_time_s);  // braking starts by the sensed speed
}

TEST_CASE("runway conditions: wet lengthens the stop, snow more, ice far beyond wet", "[faults][runway]") {
    const LandingResult wet = run_paper_sim({}, "isbs", "wet").landing;
    const LandingResult snow = run_paper_sim({}, "isbs", "snow").landing;
    const LandingResult icy = run_paper_sim({}, "isbs", "icy").landing;
    const LandingResult dry = run_paper_sim({}, "isbs", "dry").landing;
    CHECK(dry.stop_distance_m == fault_free().stop_distance_m);
    CHECK(wet.stop_distance_m > 1.15 * dry.stop_distance_m);
    CHECK(snow.stop_distance_m > 1.3 * wet.stop_distance_m);
    CHECK(icy.stop_distance_m > 2.0 * wet.stop_distance_m);
    for (const LandingResult* r : {&wet, &snow, &icy}) CHECK(r->stopped);
}

TEST_CASE("a fault leaves the trajectory identical to the fault-free one before its onset tick", "[faults][onset]") {
    StateRecorder healthy, faulted;
    run_paper_sim({}, "isbs", "", 600, &healthy);
    run_paper_sim({"servo-leakage:k=10@20.0025"}, "isbs", "", 600, &faulted);
    const std::size_t onset_tick = 4001;  // the first tick at or after 20.0025 s
    REQUIRE(faulted.states.size() > onset_tick + 1);
    for (std::size_t i = 0; i <= onset_tick; ++i) REQUIRE(faulted.states[i] == healthy.states[i]);
    CHECK(faulted.states[onset_tick + 1] != healthy.states[onset_tick + 1]);
}

TEST_CASE("a fault acts from the first tick at or after its onset", "[faults][onset]") {
    StateRecorder at_tick, just_after;
    run_paper_sim({"pump-shaft-shear@15"}, "isbs", "", 120, &at_tick);
    run_paper_sim({"pump-shaft-shear@14.9999"}, "isbs", "", 120, &just_after);
    CHECK(at_tick.states.size() == just_after.states.size());
    CHECK(at_tick.states.back() == just_after.states.back());
}

TEST_CASE("several faults act in one landing, each from its own onset", "[faults][onset]") {
    const LandingResult both = run_paper_sim({"servo-leakage:k=4@5", "relief-stuck-open:k_stuck=2e-13@25"}).landing;
    const LandingResult leak_only = run_paper_sim({"servo-leakage:k=4@5"}).landing;
    CHECK(both.supply_pressure_at_stop_pa < leak_only.supply_pressure_at_stop_pa);
}

TEST_CASE("a runway condition changes the plant only, never the controller's nominal runway", "[faults][runway]") {
    RunSpec spec;
    spec.plant = load_scenario("paper-sim").parameters;
    spec.runway = "wet";
    const Parameters plant = prepare_plant(spec);
    CHECK(plant.runway.D == 0.16);
    CHECK(plant.runway.B == 12);
    CHECK(spec.plant.runway.D == 0.232);
    CHECK(design_controller(spec.plant).nominal.runway.D == 0.232);
}

TEST_CASE("runway.friction_factor scales the true peak friction, a drawn condition's too, and 1 changes no bit",
          "[faults][runway]") {
    RunSpec spec;
    spec.plant = load_scenario("paper-sim").parameters;
    CHECK(prepare_plant(spec).runway.D == spec.plant.runway.D);
    spec.plant.run.runway_friction_factor = 0.9;
    CHECK(prepare_plant(spec).runway.D == 0.232 * 0.9);
    spec.runway = "wet";
    const Parameters wet = prepare_plant(spec);
    CHECK(wet.runway.D == 0.16 * 0.9);
    CHECK(wet.runway.B == 12);
    CHECK(design_controller(spec.plant).nominal.runway.D == 0.232);
    // Less friction, a longer stop.
    LandingWorkspace workspace;
    const LandingResult scaled =
        simulate_run(spec, design_controller(spec.plant), integrator_settings(spec.plant), workspace).landing;
    CHECK(scaled.stop_distance_m > run_paper_sim({}, "isbs", "wet").landing.stop_distance_m);
}
