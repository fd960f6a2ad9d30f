// docs/model.md §12: what the reference scenarios must reproduce, each row with its
// tolerance (paper Fig. 14 simulation and Fig. 18 bench test).

#include <catch2/catch.hpp>

#include "landing.h"
#include "scenario.h"

using namespace isbs;

namespace {

const LandingResult& paper_sim() {
    static const LandingResult result = simulate_landing(load_scenario("paper-sim").parameters);
    return result;
}

const LandingResult& paper_bench() {
    static const LandingResult result = simulate_landing(load_scenario("paper-bench").parameters);
    return result;
}

}  // namespace

TEST_CASE("paper-sim stops in 32.5 s +-5 % from touchdown", "[reference][paper-sim]") {
    REQUIRE(paper_sim().stopped);
    CHECK(paper_sim().status == LandingStatus::ok);
    CHECK(paper_sim().stop_time_s == Approx(32.5).epsilon(0.05));
}

TEST_CASE("paper-sim stops in 1312 m +-5 % from touchdown", "[reference][paper-sim]") {
    CHECK(paper_sim().stop_distance_m == Approx(1312).epsilon(0.05));
}

TEST_CASE("paper-sim mean slip while anti-skid is on is 0.13-0.17", "[reference][paper-sim]") {
    REQUIRE(paper_sim().slip_mean.has_value());
    CHECK(*paper_sim().slip_mean >= 0.13);
    CHECK(*paper_sim().slip_mean <= 0.17);
}

TEST_CASE("paper-sim accumulator peak pressure is 21 MPa +-1 MPa", "[reference][paper-sim]") {
    CHECK(paper_sim().supply_pressure_peak_pa == Approx(21e6).margin(1e6));
}

TEST_CASE("paper-sim supply pressure at stop is 8-13 MPa", "[reference][paper-sim]") {
    CHECK(paper_sim().supply_pressure_at_stop_pa >= 8e6);
    CHECK(paper_sim().supply_pressure_at_stop_pa <= 13e6);
}

TEST_CASE("paper-sim accumulator starts to supply at 3.5-7 m/s", "[reference][paper-sim]") {
    REQUIRE(paper_sim().accumulator_supply_speed_mps.has_value());
    CHECK(*paper_sim().accumulator_supply_speed_mps >= 3.5);
    CHECK(*paper_sim().accumulator_supply_speed_mps <= 7.0);
}

TEST_CASE("paper-sim median brake pressure while anti-skid is on is 5-7 MPa", "[reference][paper-sim]") {
    REQUIRE(paper_sim().brake_pressure_median_pa.has_value());
    CHECK(*paper_sim().brake_pressure_median_pa >= 5e6);
    CHECK(*paper_sim().brake_pressure_median_pa <= 7e6);
}

TEST_CASE("paper-sim peak pump shaft torque is 2-4 N m", "[reference][paper-sim]") {
    CHECK(paper_sim().pump_torque_max_nm >= 2.0);
    CHECK(paper_sim().pump_torque_max_nm <= 4.0);
}

TEST_CASE("paper-sim pump recovers a small part of the kinetic energy (about 4.4 kJ)", "[reference][paper-sim]") {
    CHECK(paper_sim().pump_energy_j == Approx(4.4e3).epsilon(0.05));
    CHECK(paper_sim().wheel_lock_time_s == 0.0);
}

TEST_CASE("paper-bench braking time is 28 s +-5 %", "[reference][paper-bench]") {
    REQUIRE(paper_bench().stopped);
    REQUIRE(paper_bench().brake_time_s.has_value());
    CHECK(*paper_bench().brake_start_time_s == Approx(3.0));
    CHECK(*paper_bench().brake_time_s == Approx(28).epsilon(0.05));
}

TEST_CASE("paper-bench braking distance is 1120 m +-5 %", "[reference][paper-bench]") {
    REQUIRE(paper_bench().brake_distance_m.has_value());
    CHECK(*paper_bench().brake_distance_m == Approx(1120).epsilon(0.05));
}

TEST_CASE("paper-bench median brake pressure is 7-9 MPa", "[reference][paper-bench]") {
    REQUIRE(paper_bench().brake_pressure_median_pa.has_value());
    CHECK(*paper_bench().brake_pressure_median_pa >= 7e6);
    CHECK(*paper_bench().brake_pressure_median_pa <= 9e6);
}

TEST_CASE("paper-bench supply pressure at stop is 8-13 MPa", "[reference][paper-bench]") {
    CHECK(paper_bench().supply_pressure_at_stop_pa >= 8e6);
    CHECK(paper_bench().supply_pressure_at_stop_pa <= 13e6);
}

TEST_CASE("default integrator settings give the paper-sim stop distance within 0.1 % of the tight-tolerance reference",
          "[reference][accuracy]") {
    const Parameters p = load_scenario("paper-sim").parameters;
    LandingWorkspace workspace;
    const LandingResult reference =
        simulate_landing(p, design_controller(p), reference_integrator_settings(), workspace);
    REQUIRE(reference.stopped);
    CHECK(paper_sim().stop_distance_m == Approx(reference.stop_distance_m).epsilon(1e-3));
    // docs/model.md §9: an independent implementation of the model converged to 1293.36 m.
    CHECK(reference.stop_distance_m == Approx(1293.36).margin(0.05));
}
