#pragma once
// The ISBS hydraulic component laws (docs/model.md §3–4), each a pure function of
// parameters and pressures. SI units: Pa, m³/s, N·m. Generic over the number type
// (a double or SIMD lanes, lanes.h) and the parameter struct (Parameters or
// PlantOf<T>), so that the plant, its Jacobian, the metrics and the tests share one law.

#include <numbers>

#include "elementary_exp.h"
#include "lanes.h"
#include "parameters.h"
#include "plant_modifiers.h"

namespace isbs {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Pump delivery Q_p = η_v ε D_p ω_p / 2π with ω_p = i max(ω, 0) [m³/s].
template <class R, class T>
inline T pump_flow_m3ps(const PumpOf<R>& pump, const T& swash_fraction, const T& wheel_speed_radps) {
    const T pump_speed_radps = pump.gear_ratio * lanes::max(wheel_speed_radps, 0.0);
    return pump.eta_volumetric * swash_fraction * pump.displacement_m3prev * pump_speed_radps / kTwoPi;
}

/// Pump shaft torque T_pump = ε D_p p_s / (2π η_m) [N·m]; the wheel sees i·T_pump.
template <class R, class T>
inline T pump_shaft_torque_nm(const PumpOf<R>& pump, const T& swash_fraction, const T& supply_pa) {
    return swash_fraction * pump.displacement_m3prev * supply_pa / (kTwoPi * pump.eta_mechanical);
}

/// Pressure-compensator target ε_ss = clamp((p_set − p_s) / Δp_reg, 0, 1).
template <class R, class T>
inline T compensator_target(const PumpOf<R>& pump, const T& supply_pa) {
    return lanes::clamp((pump.set_pressure_pa - supply_pa) / pump.regulation_band_pa, 0.0, 1.0);
}

/// dε_ss/dp_s: −1/Δp_reg inside the regulation band, 0 outside.
template <class R, class T>
inline T compensator_slope(const PumpOf<R>& pump, const T& supply_pa) {
    const T raw = (pump.set_pressure_pa - supply_pa) / pump.regulation_band_pa;
    return lanes::select<T>(raw > 0.0 && raw < 1.0, -1.0 / pump.regulation_band_pa, 0.0);
}

/// Security-valve flow Q_rel = K_rel max(0, p_s − p_crack) [m³/s].
template <class R, class T>
inline T relief_flow_m3ps(const ReliefOf<R>& relief, const T& supply_pa) {
    return relief.gain_m3pspa * lanes::max(0.0, supply_pa - relief.crack_pressure_pa);
}

/// Supply-node capacitance C_s = V_line/β + [p_s > p0] V_gas/(κ p_s),
/// V_gas = V0 (p0/p_s)^(1/κ) [m³/Pa]; `slope` receives dC_s/dp_s = −(1 + 1/κ) (C_s − V_line/β)/p_s.
template <class P, class T>
inline T supply_capacitance_m3ppa(const P& p, const T& supply_pa, T* slope = nullptr) {
    const T line = p.supply.line_volume_m3 / p.fluid.bulk_modulus_pa;
    const auto& acc = p.accumulator;
    const T inverse_exponent = 1.0 / acc.polytropic_exponent;
    const T gas_volume_m3 = acc.gas_volume_m3 * elementary::pow_positive(acc.precharge_pa / supply_pa, inverse_exponent);
    const T gas = gas_volume_m3 / (acc.polytropic_exponent * supply_pa);
    const auto charged = supply_pa > acc.precharge_pa && acc.gas_volume_m3 > 0.0;
    if (slope) *slope = lanes::select<T>(charged, -(1.0 + inverse_exponent) * gas / supply_pa, 0.0);
    return charged ? line + gas : line;
}

/// Regularised orifice law sqrt_ε(Δp) = Δp / sqrt(|Δp| + Δp_ε) [√Pa].
template <class T, class E>
inline T orifice_sqrt(const T& dp_pa, const E& eps_pa) {
    return dp_pa / lanes::sqrt(lanes::abs(dp_pa) + eps_pa);
}

/// d sqrt_ε/dΔp = (|Δp| + 2 Δp_ε) / (2 (|Δp| + Δp_ε)^(3/2)).
template <class T, class E>
inline T orifice_sqrt_slope(const T& dp_pa, const E& eps_pa) {
    const T a = lanes::abs(dp_pa) + eps_pa;
    return (a + eps_pa) / (2.0 * a * lanes::sqrt(a));
}

/// Servo main-stage spool demand k_fb (p_cmd − p_b) / p_fbref, before the ±1 stops.
template <class R, class T>
inline T spool_demand(const ServoOf<R>& servo, const T& command_pa, const T& brake_pa) {
    return servo.feedback_gain * (command_pa - brake_pa) / servo.feedback_reference_pa;
}

/// Servo main-stage spool target clamp(k_fb (p_cmd − p_b) / p_fbref, −1, 1).
template <class R, class T>
inline T spool_target(const ServoOf<R>& servo, const T& command_pa, const T& brake_pa) {
    return lanes::clamp(spool_demand(servo, command_pa, brake_pa), -1.0, 1.0);
}

/// The pressure drop across the open servo land: p_s − p_b from supply for x_v ≥ 0, p_b to tank for x_v < 0.
template <class T>
inline T servo_pressure_drop_pa(const T& spool, const T& supply_pa, const T& brake_pa) {
    return spool >= 0.0 ? supply_pa - brake_pa : brake_pa;
}

/// Servo main-stage flow into the brake K_v x_v sqrt_ε(Δp) [m³/s].
template <class R, class T>
inline T servo_flow_m3ps(const ServoOf<R>& servo, const T& spool, const T& supply_pa, const T& brake_pa) {
    return servo.flow_gain_m3pssqrtpa * spool *
           orifice_sqrt(servo_pressure_drop_pa(spool, supply_pa, brake_pa), servo.orifice_eps_pa);
}

/// Brake-chamber capacitance C_b = V_b/β + A_b²/K_d + σ(p_b) V_gap/p_contact,
/// σ = 1/(1 + exp((p_b − p_contact)/w_c)) [m³/Pa]; `slope` receives dC_b/dp_b = −σ(1 − σ) V_gap/(p_contact w_c).
template <class P, class T>
inline T brake_capacitance_m3ppa(const P& p, const T& brake_pa, T* slope = nullptr) {
    const auto& act = p.actuator;
    const T exponent = lanes::clamp((brake_pa - act.contact_pressure_pa) / act.contact_width_pa, -700.0, 700.0);
    const T clearance_share = 1.0 / (1.0 + elementary::exp(exponent));
    const T gap = act.gap_volume_m3 / act.contact_pressure_pa;
    if (slope) *slope = -(clearance_share * (1.0 - clearance_share)) * gap / act.contact_width_pa;
    return act.volume_m3 / p.fluid.bulk_modulus_pa + act.compliance_m3ppa + clearance_share * gap;
}

/// Backup motor pump (docs/model.md §5): Q = min(Q_max, η P_max / max(p_s, p_floor)) · ε_ss(p_s) [m³/s],
/// power-limited and destroked by the same compensator law as the ISBS pump; `slope` receives dQ/dp_s.
template <class R, class T>
inline T motor_flow_m3ps(const MotorSourceOf<R>& motor, const PumpOf<R>& pump, const R& pressure_floor_pa,
                         const T& supply_pa, T* slope = nullptr) {
    const T power_limited = motor.efficiency * motor.power_max_w / lanes::max(supply_pa, pressure_floor_pa);
    const T limited = lanes::min(motor.flow_max_m3ps, power_limited);
    const T destroke = compensator_target(pump, supply_pa);
    if (slope) {
        const auto on_power_curve = power_limited < motor.flow_max_m3ps && supply_pa > pressure_floor_pa;
        const T limited_slope = lanes::select<T>(on_power_curve, -power_limited / supply_pa, 0.0);
        *slope = limited_slope * destroke + limited * compensator_slope(pump, supply_pa);
    }
    return limited * destroke;
}

/// Central hydraulic line (docs/model.md §5): Q = K_line max(0, sqrt_ε(p_central − p_s)) [m³/s];
/// `slope` receives dQ/dp_s.
template <class R, class T>
inline T central_flow_m3ps(const CentralSourceOf<R>& central, const R& eps_pa, const T& supply_pa,
                           T* slope = nullptr) {
    const T drop_pa = central.supply_pressure_pa - supply_pa;
    const T root = orifice_sqrt(drop_pa, eps_pa);
    if (slope)
        *slope = lanes::select<T>(root > 0.0, -central.line_gain_m3pssqrtpa * orifice_sqrt_slope(drop_pa, eps_pa), 0.0);
    return central.line_gain_m3pssqrtpa * lanes::max(0.0, root);
}

}  // namespace isbs
