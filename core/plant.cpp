#include "plant.h"

#include <cmath>

#include "hydraulics.h"
#include "tyre.h"

namespace isbs {

State plant_rates(const Parameters& p, const State& y, const PlantInputs& u, PlantOutputs& out) {
    const double v = y[kGroundSpeed];
    const double omega = y[kWheelSpeed];
    const double p_s = y[kSupplyPressure];
    const double p_b = y[kBrakePressure];
    const double x_v = y[kSpoolPosition];
    const double eps = y[kSwashFraction];
    const double R = p.wheel.radius_m;

    // Aircraft and tyre (§2).
    const double q = dynamic_pressure_pa(p.env, v);
    out.drag_force_n = q * p.aircraft.drag_coefficient * p.aircraft.wing_area_m2;
    out.vertical_load_n = vertical_load_n(p, v);
    out.slip = slip_ratio(p, v, omega);
    out.friction_force_n = magic_formula(p.runway, out.slip) * out.vertical_load_n;
    const double wheel_direction = std::tanh(omega / p.brake.omega_eps_radps);
    out.rolling_moment_nm =
        (p.aircraft.rolling_f0 + p.aircraft.rolling_f1_spm * v) * out.vertical_load_n * R * wheel_direction;

    // Brake (§3).
    out.brake_torque_nm = p.brake.torque_gain_nmpa * std::fmax(0.0, p_b - p.brake.return_pressure_pa) * wheel_direction;

    // Pump, relief, backup sources, leakage, servo-valve (§4–5).
    const PlantModifiers& m = u.modifiers;
    const bool servo_supplied = u.shutoff_open && !m.servo_supply_blocked;
    out.pump_flow_m3ps = m.pump_drive_intact ? pump_flow_m3ps(p.pump, eps, omega) : 0.0;
    out.pump_shaft_torque_nm = m.pump_drive_intact ? pump_shaft_torque_nm(p.pump, eps, p_s) : 0.0;
    out.relief_flow_m3ps = relief_flow_m3ps(p.relief, p_s) + m.extra_supply_leak_m3pspa * p_s;
    out.backup_flow_m3ps = 0.0;
    if (m.motor_on) out.backup_flow_m3ps += motor_flow_m3ps(m.motor, p.pump, p.motors.pressure_floor_pa, p_s);
    if (m.central_connected) out.backup_flow_m3ps += central_flow_m3ps(m.central, p.servo.orifice_eps_pa, p_s);
    out.pilot_leak_m3ps = servo_supplied ? m.pilot_leak_factor * p.servo.pilot_leak_m3pspa * p_s : 0.0;
    out.servo_flow_m3ps = servo_supplied ? servo_flow_m3ps(p.servo, x_v, p_s, p_b) : 0.0;
    out.brake_leak_m3ps = p.actuator.leak_m3pspa * p_b;
    const double servo_from_supply = x_v >= 0.0 ? out.servo_flow_m3ps : 0.0;

    State rates;
    rates[kDistance] = v;
    rates[kGroundSpeed] = -(out.friction_force_n + out.drag_force_n) / p.aircraft.mass_kg;
    rates[kWheelSpeed] = (out.friction_force_n * R - out.brake_torque_nm - p.pump.gear_ratio * out.pump_shaft_torque_nm -
                          out.rolling_moment_nm) /
                         p.wheel.inertia_kgm2;
    rates[kSupplyPressure] =
        (out.pump_flow_m3ps + out.backup_flow_m3ps - out.relief_flow_m3ps - out.pilot_leak_m3ps - servo_from_supply) /
        supply_capacitance_m3ppa(p, p_s);
    rates[kBrakePressure] = (out.servo_flow_m3ps - out.brake_leak_m3ps) / brake_capacitance_m3ppa(p, p_b);
    rates[kSpoolPosition] =
        (spool_target(p.servo, u.pressure_command_pa, p_b) - x_v) / p.servo.time_constant_s;
    rates[kSwashFraction] = (compensator_target(p.pump, p_s) - eps) / p.pump.swash_time_constant_s;
    return rates;
}

State initial_state(const Parameters& p) {
    State y;
    y[kDistance] = 0.0;
    y[kGroundSpeed] = p.run.touchdown_speed_mps;
    y[kWheelSpeed] = 0.0;
    y[kSupplyPressure] = p.supply.initial_pressure_pa;
    y[kBrakePressure] = 0.0;
    y[kSpoolPosition] = 0.0;
    y[kSwashFraction] = 1.0;
    return y;
}

State state_scales(const Parameters& p) {
    const double v0 = p.run.touchdown_speed_mps;
    State scale;
    scale[kDistance] = v0 * 1.0;  // one second of roll
    scale[kGroundSpeed] = v0;
    scale[kWheelSpeed] = v0 / p.wheel.radius_m;
    scale[kSupplyPressure] = p.pump.set_pressure_pa;
    scale[kBrakePressure] = p.pump.set_pressure_pa;
    scale[kSpoolPosition] = 1.0;
    scale[kSwashFraction] = 1.0;
    return scale;
}

}  // namespace isbs
