// Analytic checks of the plant and integrator together: uniform deceleration
// under a constant brake torque, and the accumulator's gas law.

#include <catch2/catch.hpp>

#include <cmath>

#include "hydraulics.h"
#include "parameter_table.h"
#include "plant.h"
#include "rosenbrock.h"
#include "tyre.h"

using namespace isbs;

namespace {

/// Slip in [0, 0.1] at which the magic formula gives friction coefficient μ.
double slip_for_friction(const TyreRunway& runway, double mu) {
    double low = 0.0, high = 0.1;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (low + high);
        (magic_formula(runway, mid) < mu ? low : high) = mid;
    }
    return 0.5 * (low + high);
}

}  // namespace

TEST_CASE("constant brake torque without aerodynamics, rolling resistance or hydraulics stops in v0^2/(2a) within 0.1 %",
          "[analytic]") {
    Parameters p = default_parameters();
    p.aircraft.drag_coefficient = 0;
    p.aircraft.lift_coefficient = 0;
    p.aircraft.rolling_f0 = 0;
    p.aircraft.rolling_f1_spm = 0;
    p.pump.displacement_m3prev = 0;  // no pump torque or flow
    const double brake_torque_nm = 4000;

    // With the shut-off valve closed no oil moves: p_b holds its initial value, so
    // T_b = k_T (p_b − p_ret) is constant while the wheel turns.
    PlantInputs inputs;
    inputs.shutoff_open = false;
    const double R = p.wheel.radius_m, J = p.wheel.inertia_kgm2, M = p.aircraft.mass_kg;

    // Rolling at a steady slip s: ωR = v(1 − s), so M v' = −F_f and J ω' = F_f R − T_b give
    // a = T_b / (R (M + J (1 − s) / R²)), with s from μ(s) M g = M a.
    double slip = 0.0, decel_mps2 = 0.0;
    for (int i = 0; i < 50; ++i) {
        decel_mps2 = brake_torque_nm / (R * (M + J * (1 - slip) / (R * R)));
        slip = slip_for_friction(p.runway, decel_mps2 / p.env.gravity_mps2);
    }

    State y = initial_state(p);
    const double v0 = y[kGroundSpeed];
    y[kWheelSpeed] = v0 * (1 - slip) / R;
    y[kBrakePressure] = p.brake.return_pressure_pa + brake_torque_nm / p.brake.torque_gain_nmpa;

    RosenbrockIntegrator integrator(IntegratorSettings{}, state_scales(p));
    const auto rates = [&](const State& s) { return derivatives(p, s, inputs); };
    int ticks = 0;
    while (y[kGroundSpeed] > p.run.stop_speed_mps && ticks < 100000) {
        REQUIRE(integrator.advance(rates, y, p.controller.period_s));
        ++ticks;
    }
    const double v_end = y[kGroundSpeed];
    const double expected_m = (v0 * v0 - v_end * v_end) / (2 * decel_mps2);
    CHECK(y[kDistance] == Approx(expected_m).epsilon(1e-3));
    CHECK(y[kBrakePressure] == Approx(p.brake.return_pressure_pa + brake_torque_nm / p.brake.torque_gain_nmpa));
}

TEST_CASE("the accumulator follows its gas law: oil stored equals V_gas(p1) - V_gas(p2) plus line compression",
          "[analytic][hydraulics]") {
    Parameters p = default_parameters();
    const Accumulator& acc = p.accumulator;
    const auto gas_volume = [&](double pressure_pa) {
        return acc.gas_volume_m3 * std::pow(acc.precharge_pa / pressure_pa, 1 / acc.polytropic_exponent);
    };

    // A constant inflow Q into the supply node from p1 > p0: Q t = ∫ C_s dp.
    const double inflow_m3ps = 5e-5;
    const double p1 = 6e6;
    State y = State::Zero();
    y[kSupplyPressure] = p1;
    const auto rates = [&](const State& s) {
        State r = State::Zero();
        r[kSupplyPressure] = inflow_m3ps / supply_capacitance_m3ppa(p, s[kSupplyPressure]);
        return r;
    };
    IntegratorSettings settings;
    settings.rtol = 1e-8;
    settings.atol_fraction = 1e-10;
    RosenbrockIntegrator integrator(settings, state_scales(p));
    const double duration_s = 0.1;
    REQUIRE(integrator.advance(rates, y, duration_s));
    const double p2 = y[kSupplyPressure];
    const double stored_m3 = gas_volume(p1) - gas_volume(p2) +
                             p.supply.line_volume_m3 / p.fluid.bulk_modulus_pa * (p2 - p1);
    CHECK(p2 > p1);
    CHECK(stored_m3 == Approx(inflow_m3ps * duration_s).epsilon(1e-6));
    // C_s is the line compliance plus −dV_gas/dp of the isentropic gas.
    for (const double pressure_pa : {6e6, 10e6, 21e6}) {
        const double dp = 1e-6 * pressure_pa;
        const double gas_compliance = (gas_volume(pressure_pa - dp) - gas_volume(pressure_pa + dp)) / (2 * dp);
        CHECK(supply_capacitance_m3ppa(p, pressure_pa) ==
              Approx(gas_compliance + p.supply.line_volume_m3 / p.fluid.bulk_modulus_pa).epsilon(1e-6));
    }
}

TEST_CASE("below the precharge only the line volume is compliant", "[analytic][hydraulics]") {
    const Parameters p = default_parameters();
    const double line = p.supply.line_volume_m3 / p.fluid.bulk_modulus_pa;
    CHECK(supply_capacitance_m3ppa(p, 0.5 * p.accumulator.precharge_pa) == Approx(line));
    CHECK(supply_capacitance_m3ppa(p, 1.01 * p.accumulator.precharge_pa) > 10 * line);
}
