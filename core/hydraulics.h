#pragma once
// The ISBS hydraulic component laws (MODEL.md §3–4), each a pure function of
// parameters and pressures. SI units: Pa, m³/s, N·m.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "parameters.h"
#include "plant_modifiers.h"

namespace isbs {

/// Pump delivery Q_p = η_v ε D_p ω_p / 2π with ω_p = i max(ω, 0) [m³/s].
inline double pump_flow_m3ps(const Pump& pump, double swash_fraction, double wheel_speed_radps) {
    const double pump_speed_radps = pump.gear_ratio * std::max(wheel_speed_radps, 0.0);
    return pump.eta_volumetric * swash_fraction * pump.displacement_m3prev * pump_speed_radps /
           (2.0 * std::numbers::pi);
}

/// Pump shaft torque T_pump = ε D_p p_s / (2π η_m) [N·m]; the wheel sees i·T_pump.
inline double pump_shaft_torque_nm(const Pump& pump, double swash_fraction, double supply_pa) {
    return swash_fraction * pump.displacement_m3prev * supply_pa / (2.0 * std::numbers::pi * pump.eta_mechanical);
}

/// Pressure-compensator target ε_ss = clamp((p_set − p_s) / Δp_reg, 0, 1).
inline double compensator_target(const Pump& pump, double supply_pa) {
    return std::clamp((pump.set_pressure_pa - supply_pa) / pump.regulation_band_pa, 0.0, 1.0);
}

/// Security-valve flow Q_rel = K_rel max(0, p_s − p_crack) [m³/s].
inline double relief_flow_m3ps(const Relief& relief, double supply_pa) {
    return relief.gain_m3pspa * std::max(0.0, supply_pa - relief.crack_pressure_pa);
}

/// Supply-node capacitance C_s = V_line/β + [p_s > p0] V_gas/(κ p_s),
/// V_gas = V0 (p0/p_s)^(1/κ) [m³/Pa].
inline double supply_capacitance_m3ppa(const Parameters& p, double supply_pa) {
    const double line = p.supply.line_volume_m3 / p.fluid.bulk_modulus_pa;
    const Accumulator& acc = p.accumulator;
    if (!(supply_pa > acc.precharge_pa) || acc.gas_volume_m3 <= 0.0) return line;
    const double gas_volume_m3 = acc.gas_volume_m3 * std::pow(acc.precharge_pa / supply_pa, 1.0 / acc.polytropic_exponent);
    return line + gas_volume_m3 / (acc.polytropic_exponent * supply_pa);
}

/// Regularised orifice law sqrt_ε(Δp) = Δp / sqrt(|Δp| + Δp_ε) [√Pa].
inline double orifice_sqrt(double dp_pa, double eps_pa) { return dp_pa / std::sqrt(std::fabs(dp_pa) + eps_pa); }

/// Servo main-stage spool target clamp(k_fb (p_cmd − p_b) / p_fbref, −1, 1).
inline double spool_target(const Servo& servo, double command_pa, double brake_pa) {
    return std::clamp(servo.feedback_gain * (command_pa - brake_pa) / servo.feedback_reference_pa, -1.0, 1.0);
}

/// Servo main-stage flow into the brake [m³/s]: from supply for x_v ≥ 0, to tank for x_v < 0.
inline double servo_flow_m3ps(const Servo& servo, double spool, double supply_pa, double brake_pa) {
    const double dp_pa = spool >= 0.0 ? supply_pa - brake_pa : brake_pa;
    return servo.flow_gain_m3pssqrtpa * spool * orifice_sqrt(dp_pa, servo.orifice_eps_pa);
}

/// Brake-chamber capacitance C_b = V_b/β + A_b²/K_d + σ(p_b) V_gap/p_contact,
/// σ = 1/(1 + exp((p_b − p_contact)/w_c)) [m³/Pa].
inline double brake_capacitance_m3ppa(const Parameters& p, double brake_pa) {
    const Actuator& act = p.actuator;
    const double exponent = std::clamp((brake_pa - act.contact_pressure_pa) / act.contact_width_pa, -700.0, 700.0);
    const double clearance_share = 1.0 / (1.0 + std::exp(exponent));
    return act.volume_m3 / p.fluid.bulk_modulus_pa + act.compliance_m3ppa +
           clearance_share * act.gap_volume_m3 / act.contact_pressure_pa;
}

/// Backup motor pump (FAULTS.md §3): Q = min(Q_max, η P_max / max(p_s, p_floor)) · ε_ss(p_s) [m³/s],
/// power-limited and destroked by the same compensator law as the ISBS pump.
inline double motor_flow_m3ps(const MotorSource& motor, const Pump& pump, double pressure_floor_pa, double supply_pa) {
    const double power_limited = motor.efficiency * motor.power_max_w / std::max(supply_pa, pressure_floor_pa);
    return std::min(motor.flow_max_m3ps, power_limited) * compensator_target(pump, supply_pa);
}

/// Central hydraulic line (FAULTS.md §3): Q = K_line max(0, sqrt_ε(p_central − p_s)) [m³/s].
inline double central_flow_m3ps(const CentralSource& central, double eps_pa, double supply_pa) {
    return central.line_gain_m3pssqrtpa * std::max(0.0, orifice_sqrt(central.supply_pressure_pa - supply_pa, eps_pa));
}

}  // namespace isbs
