// The component laws of docs/model.md §3–4 on their own.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "hydraulics.h"
#include "parameter_table.h"
#include "plant.h"

using namespace isbs;

TEST_CASE("the regularised orifice law is odd, tends to sqrt(dp) and is smooth at zero", "[hydraulics]") {
    const double eps = 1e4;
    CHECK(orifice_sqrt(0.0, eps) == 0.0);
    CHECK(orifice_sqrt(-2e6, eps) == -orifice_sqrt(2e6, eps));
    CHECK(orifice_sqrt(1e7, eps) == Approx(std::sqrt(1e7)).epsilon(1e-3));
    CHECK(orifice_sqrt(1.0, eps) == Approx(1.0 / std::sqrt(1.0 + eps)));
}

TEST_CASE("pump delivers eta_v eps D_p omega_p / 2 pi, nothing when the wheel turns backwards", "[hydraulics]") {
    const Pump pump = default_parameters().pump;
    const double omega = 100.0;
    CHECK(pump_flow_m3ps(pump, 1.0, omega) ==
          Approx(pump.eta_volumetric * pump.displacement_m3prev * pump.gear_ratio * omega / (2 * std::numbers::pi)));
    CHECK(pump_flow_m3ps(pump, 0.5, omega) == Approx(0.5 * pump_flow_m3ps(pump, 1.0, omega)));
    CHECK(pump_flow_m3ps(pump, 1.0, -5.0) == 0.0);
}

TEST_CASE("the compensator destrokes the pump across the regulation band below p_set", "[hydraulics]") {
    const Pump pump = default_parameters().pump;
    CHECK(compensator_target(pump, 0.0) == 1.0);
    CHECK(compensator_target(pump, pump.set_pressure_pa - pump.regulation_band_pa) == Approx(1.0));
    CHECK(compensator_target(pump, pump.set_pressure_pa - 0.5 * pump.regulation_band_pa) == Approx(0.5));
    CHECK(compensator_target(pump, pump.set_pressure_pa) == 0.0);
}

TEST_CASE("the security valve opens only above its cracking pressure", "[hydraulics]") {
    const Relief relief = default_parameters().relief;
    CHECK(relief_flow_m3ps(relief, relief.crack_pressure_pa) == 0.0);
    CHECK(relief_flow_m3ps(relief, relief.crack_pressure_pa + 1e5) == Approx(relief.gain_m3pspa * 1e5));
}

TEST_CASE("the servo-valve feeds the brake from supply when open, drains it to tank when reversed", "[hydraulics]") {
    const Servo servo = default_parameters().servo;
    CHECK(servo_flow_m3ps(servo, 0.5, 20e6, 5e6) > 0);
    CHECK(servo_flow_m3ps(servo, 0.5, 5e6, 20e6) < 0);   // drained supply: oil flows back
    CHECK(servo_flow_m3ps(servo, -0.5, 20e6, 5e6) < 0);  // to tank
    CHECK(servo_flow_m3ps(servo, -0.5, 20e6, 5e6) ==
          Approx(-0.5 * servo.flow_gain_m3pssqrtpa * orifice_sqrt(5e6, servo.orifice_eps_pa)));
    CHECK(spool_target(servo, 30e6, 0.0) == 1.0);
    CHECK(spool_target(servo, 0.0, 30e6) == -1.0);
}

TEST_CASE("the brake chamber takes up its clearance below the contact pressure", "[hydraulics]") {
    const Parameters p = default_parameters();
    const double stiff = p.actuator.volume_m3 / p.fluid.bulk_modulus_pa + p.actuator.compliance_m3ppa;
    CHECK(brake_capacitance_m3ppa(p, 0.0) == Approx(stiff + p.actuator.gap_volume_m3 / p.actuator.contact_pressure_pa).epsilon(1e-3));
    CHECK(brake_capacitance_m3ppa(p, p.actuator.contact_pressure_pa) ==
          Approx(stiff + 0.5 * p.actuator.gap_volume_m3 / p.actuator.contact_pressure_pa));
    CHECK(brake_capacitance_m3ppa(p, 10e6) == Approx(stiff));
}

TEST_CASE("with the shut-off valve closed no oil reaches the servo-valve and the pilot does not leak", "[hydraulics]") {
    const Parameters p = default_parameters();
    State y = initial_state(p);
    y[kSupplyPressure] = 20e6;
    y[kSpoolPosition] = 1.0;
    PlantInputs closed;
    closed.pressure_command_pa = 10e6;
    const PlantOutputs shut = plant_outputs(p, y, closed);
    CHECK(shut.servo_flow_m3ps == 0.0);
    CHECK(shut.pilot_leak_m3ps == 0.0);
    PlantInputs open = closed;
    open.shutoff_open = true;
    const PlantOutputs flowing = plant_outputs(p, y, open);
    CHECK(flowing.pilot_leak_m3ps == Approx(p.servo.pilot_leak_m3pspa * 20e6));
    CHECK(flowing.servo_flow_m3ps > 0.0);
}
