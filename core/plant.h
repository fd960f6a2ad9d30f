#pragma once
// The plant: aircraft taxiing, tyre, brake and ISBS hydraulics (docs/model.md §2–4)
// as one pure function from (parameters, state, held inputs) to state rates, and
// its Jacobian in closed form. Written once, generic over the number type T: a
// double for one landing, SIMD lanes (lanes.h) for W landings at once.

#include <array>
#include <cstring>
#include <type_traits>

#include "hydraulics.h"
#include "lanes.h"
#include "parameters.h"
#include "plant_modifiers.h"
#include "state.h"
#include "tyre.h"

namespace isbs {

/// What is held constant over one controller period (zero-order hold).
struct PlantInputs {
    double pressure_command_pa = 0.0;  ///< p_cmd to the servo-valve
    bool shutoff_open = false;         ///< the controller opened the shut-off valve
    PlantModifiers modifiers;          ///< faults and backup sources (none by default)
};

/// The parameters the plant reads, named as in Parameters, in the number type T.
template <class T>
struct PlantOf {
    EnvironmentOf<T> env;
    AircraftOf<T> aircraft;
    WheelOf<T> wheel;
    TyreRunwayOf<T> runway;
    BrakeOf<T> brake;
    PumpOf<T> pump;
    ReliefOf<T> relief;
    SupplyOf<T> supply;
    FluidOf<T> fluid;
    AccumulatorOf<T> accumulator;
    ServoOf<T> servo;
    ActuatorOf<T> actuator;
    MotorLawParametersOf<T> motors;
};

/// PlantInputs in the number type T; switches are 1 (on) or 0 (off).
template <class T>
struct PlantInputsOf {
    T pressure_command_pa{};
    T shutoff_open{};
    T pump_drive_intact{};
    T pilot_leak_factor{};
    T extra_supply_leak_m3pspa{};
    T servo_supply_blocked{};
    T motor_on{};
    MotorSourceOf<T> motor;
    T central_connected{};
    CentralSourceOf<T> central;
};

/// Intermediate quantities of one evaluation: forces, torques and flows.
template <class T>
struct PlantOutputsOf {
    T slip{};                   ///< s = (v − ωR)/max(v, floor)
    T vertical_load_n{};
    T friction_force_n{};       ///< F_f = μ(s) F_v
    T drag_force_n{};
    T rolling_moment_nm{};      ///< M_r tanh(ω/ω_ε), as it acts on the wheel
    T brake_torque_nm{};
    T pump_shaft_torque_nm{};   ///< T_pump (the wheel sees i·T_pump)
    T pump_flow_m3ps{};
    T relief_flow_m3ps{};       ///< security valve, plus any stuck-open leak
    T backup_flow_m3ps{};       ///< motor or central line into the supply node
    T pilot_leak_m3ps{};
    T servo_flow_m3ps{};
    T brake_leak_m3ps{};
};
using PlantOutputs = PlantOutputsOf<double>;

/// The plant's parameters of one landing.
PlantOf<double> plant_of(const Parameters& p);
/// The held inputs of one period as numbers.
PlantInputsOf<double> inputs_of(const PlantInputs& u);

/// Writes `one` (a struct of doubles) into lane `lane` of `lanes` (the same struct of T):
/// field k of lane i is the double at byte (k W + i) · 8 of `lanes`.
template <class T, template <class> class Struct>
void set_lane(Struct<T>& lanes, int lane, const Struct<double>& one) {
    constexpr std::size_t kFields = sizeof(Struct<double>) / sizeof(double);
    constexpr std::size_t kWidth = sizeof(T) / sizeof(double);
    static_assert(std::is_trivially_copyable_v<Struct<T>> && sizeof(Struct<T>) == kFields * sizeof(T));
    auto* wide = reinterpret_cast<unsigned char*>(&lanes);
    const auto* values = reinterpret_cast<const unsigned char*>(&one);
    for (std::size_t k = 0; k < kFields; ++k)
        std::memcpy(wide + (k * kWidth + static_cast<std::size_t>(lane)) * sizeof(double), values + k * sizeof(double),
                    sizeof(double));
}

/// dy/dt at (p, y, u); fills `out` with the intermediate quantities and, when
/// `jacobian` is given, ∂(dy/dt)/∂y in closed form from the same quantities,
/// J[row][column] = ∂ rate_row / ∂ y_column. At the laws' kinks (clamps, max(0, ·),
/// the spool's sign) J takes the one-sided slope the rate uses there; tests check it
/// against finite differences. The rates are the same bits with or without J.
template <class T>
StateOf<T> plant_rates(const PlantOf<T>& p, const StateOf<T>& y, const PlantInputsOf<T>& u, PlantOutputsOf<T>& out,
                       MatrixOf<T>* jacobian = nullptr) {
    const T& v = y[kGroundSpeed];
    const T& omega = y[kWheelSpeed];
    const T& p_s = y[kSupplyPressure];
    const T& p_b = y[kBrakePressure];
    const T& x_v = y[kSpoolPosition];
    const T& eps = y[kSwashFraction];
    const T& R = p.wheel.radius_m;
    const T zero = lanes::splat<T>(0.0);
    const bool slopes = jacobian != nullptr;

    // Aircraft and tyre (§2).
    const T q = dynamic_pressure_pa(p.env, v);
    out.drag_force_n = q * p.aircraft.drag_coefficient * p.aircraft.wing_area_m2;
    out.vertical_load_n = vertical_load_n(p, v);
    out.slip = slip_ratio(p, v, omega);
    T mu_slope = zero;
    const T mu = slopes ? magic_formula(p.runway, out.slip, mu_slope) : magic_formula(p.runway, out.slip);
    out.friction_force_n = mu * out.vertical_load_n;
    const T wheel_direction = elementary::tanh(omega / p.brake.omega_eps_radps);
    const T rolling_coefficient = p.aircraft.rolling_f0 + p.aircraft.rolling_f1_spm * v;
    out.rolling_moment_nm = rolling_coefficient * out.vertical_load_n * R * wheel_direction;

    // Brake (§3).
    const T brake_pressure = lanes::max(0.0, p_b - p.brake.return_pressure_pa);
    out.brake_torque_nm = p.brake.torque_gain_nmpa * brake_pressure * wheel_direction;

    // Pump, relief, backup sources, leakage, servo-valve (§4–5).
    const auto intact = u.pump_drive_intact != 0.0;
    const auto servo_supplied = u.shutoff_open != 0.0 && u.servo_supply_blocked == 0.0;
    out.pump_flow_m3ps = lanes::select<T>(intact, pump_flow_m3ps(p.pump, eps, omega), 0.0);
    out.pump_shaft_torque_nm = lanes::select<T>(intact, pump_shaft_torque_nm(p.pump, eps, p_s), 0.0);
    out.relief_flow_m3ps = relief_flow_m3ps(p.relief, p_s) + u.extra_supply_leak_m3pspa * p_s;
    // Backup sources are evaluated only when some lane has one on (each lane selects its own).
    const auto motor_on = u.motor_on != 0.0;
    const auto central_on = u.central_connected != 0.0;
    T motor = zero, central = zero, motor_dps = zero, central_dps = zero;
    if (lanes::any(motor_on))
        motor = motor_flow_m3ps(u.motor, p.pump, p.motors.pressure_floor_pa, p_s, slopes ? &motor_dps : nullptr);
    if (lanes::any(central_on))
        central = central_flow_m3ps(u.central, p.servo.orifice_eps_pa, p_s, slopes ? &central_dps : nullptr);
    out.backup_flow_m3ps = (0.0 + lanes::select<T>(motor_on, motor, 0.0)) + lanes::select<T>(central_on, central, 0.0);
    out.pilot_leak_m3ps =
        lanes::select<T>(servo_supplied, u.pilot_leak_factor * p.servo.pilot_leak_m3pspa * p_s, 0.0);
    out.servo_flow_m3ps = lanes::select<T>(servo_supplied, servo_flow_m3ps(p.servo, x_v, p_s, p_b), 0.0);
    out.brake_leak_m3ps = p.actuator.leak_m3pspa * p_b;
    const auto from_supply = x_v >= 0.0;
    const T servo_from_supply = lanes::select<T>(from_supply, out.servo_flow_m3ps, 0.0);
    const T supply_inflow =
        out.pump_flow_m3ps + out.backup_flow_m3ps - out.relief_flow_m3ps - out.pilot_leak_m3ps - servo_from_supply;
    const T brake_inflow = out.servo_flow_m3ps - out.brake_leak_m3ps;
    T supply_capacitance_slope = zero, brake_capacitance_slope = zero;
    const T supply_capacitance = supply_capacitance_m3ppa(p, p_s, slopes ? &supply_capacitance_slope : nullptr);
    const T brake_capacitance = brake_capacitance_m3ppa(p, p_b, slopes ? &brake_capacitance_slope : nullptr);

    StateOf<T> rates;
    rates[kDistance] = v;
    rates[kGroundSpeed] = -(out.friction_force_n + out.drag_force_n) / p.aircraft.mass_kg;
    rates[kWheelSpeed] = (out.friction_force_n * R - out.brake_torque_nm - p.pump.gear_ratio * out.pump_shaft_torque_nm -
                          out.rolling_moment_nm) /
                         p.wheel.inertia_kgm2;
    rates[kSupplyPressure] = supply_inflow / supply_capacitance;
    rates[kBrakePressure] = brake_inflow / brake_capacitance;
    rates[kSpoolPosition] = (spool_target(p.servo, u.pressure_command_pa, p_b) - x_v) / p.servo.time_constant_s;
    rates[kSwashFraction] = (compensator_target(p.pump, p_s) - eps) / p.pump.swash_time_constant_s;
    if (!slopes) return rates;

    // The Jacobian. Tyre, aerodynamics and rolling resistance as functions of v and ω:
    const T dq_dv = p.env.air_density_kgpm3 * v;
    const T drag_slope = dq_dv * p.aircraft.drag_coefficient * p.aircraft.wing_area_m2;
    const auto load_varies = !(p.aircraft.fixed_load_n > 0.0) && out.vertical_load_n > 0.0;
    const T load_slope =
        lanes::select<T>(load_varies, -(dq_dv * p.aircraft.lift_coefficient * p.aircraft.wing_area_m2), 0.0);
    const auto on_floor = v < p.wheel.slip_speed_floor_mps;
    const T slip_denominator = lanes::max(v, p.wheel.slip_speed_floor_mps);
    const T slip_dv = on_floor ? 1.0 / slip_denominator : omega * R / (v * v);
    const T slip_domega = -R / slip_denominator;
    const T friction_dv = mu_slope * slip_dv * out.vertical_load_n + mu * load_slope;
    const T friction_domega = mu_slope * slip_domega * out.vertical_load_n;
    const T direction_slope = (1.0 - wheel_direction * wheel_direction) / p.brake.omega_eps_radps;
    const T rolling_dv =
        (p.aircraft.rolling_f1_spm * out.vertical_load_n + rolling_coefficient * load_slope) * R * wheel_direction;
    const T rolling_domega = rolling_coefficient * out.vertical_load_n * R * direction_slope;
    const T brake_dpb =
        lanes::select<T>(p_b > p.brake.return_pressure_pa, p.brake.torque_gain_nmpa * wheel_direction, 0.0);
    const T brake_domega = p.brake.torque_gain_nmpa * brake_pressure * direction_slope;

    // Pump (ε, ω, p_s).
    const T pump_gain = p.pump.eta_volumetric * p.pump.displacement_m3prev / kTwoPi;
    const T pump_flow_deps =
        lanes::select<T>(intact, pump_gain * (p.pump.gear_ratio * lanes::max(omega, 0.0)), 0.0);
    const T pump_flow_domega = lanes::select<T>(intact && omega > 0.0, pump_gain * eps * p.pump.gear_ratio, 0.0);
    const T torque_gain = p.pump.displacement_m3prev / (kTwoPi * p.pump.eta_mechanical);
    const T pump_torque_deps = lanes::select<T>(intact, torque_gain * p_s, 0.0);
    const T pump_torque_dps = lanes::select<T>(intact, torque_gain * eps, 0.0);

    // Supply node N_s / C_s(p_s) and brake chamber N_b / C_b(p_b).
    const T relief_dps = lanes::select<T>(p_s > p.relief.crack_pressure_pa, p.relief.gain_m3pspa, 0.0) +
                         u.extra_supply_leak_m3pspa;
    const T backup_dps = lanes::select<T>(motor_on, motor_dps, 0.0) + lanes::select<T>(central_on, central_dps, 0.0);
    const T pilot_dps = lanes::select<T>(servo_supplied, u.pilot_leak_factor * p.servo.pilot_leak_m3pspa, 0.0);
    const T drop = servo_pressure_drop_pa(x_v, p_s, p_b);
    const T servo_dxv =
        lanes::select<T>(servo_supplied, p.servo.flow_gain_m3pssqrtpa * orifice_sqrt(drop, p.servo.orifice_eps_pa), 0.0);
    const T servo_drop = lanes::select<T>(
        servo_supplied, p.servo.flow_gain_m3pssqrtpa * x_v * orifice_sqrt_slope(drop, p.servo.orifice_eps_pa), 0.0);
    const T servo_dps = from_supply ? servo_drop : zero;
    const T servo_dpb = from_supply ? -servo_drop : servo_drop;

    MatrixOf<T>& J = *jacobian;
    for (auto& row : J) row.fill(zero);
    const T& M = p.aircraft.mass_kg;
    const T& inertia = p.wheel.inertia_kgm2;
    J[kDistance][kGroundSpeed] = lanes::splat<T>(1.0);
    J[kGroundSpeed][kGroundSpeed] = -(friction_dv + drag_slope) / M;
    J[kGroundSpeed][kWheelSpeed] = -friction_domega / M;
    J[kWheelSpeed][kGroundSpeed] = (friction_dv * R - rolling_dv) / inertia;
    J[kWheelSpeed][kWheelSpeed] = (friction_domega * R - brake_domega - rolling_domega) / inertia;
    J[kWheelSpeed][kSupplyPressure] = -(p.pump.gear_ratio * pump_torque_dps) / inertia;
    J[kWheelSpeed][kBrakePressure] = -brake_dpb / inertia;
    J[kWheelSpeed][kSwashFraction] = -(p.pump.gear_ratio * pump_torque_deps) / inertia;
    J[kSupplyPressure][kWheelSpeed] = pump_flow_domega / supply_capacitance;
    J[kSupplyPressure][kSupplyPressure] =
        (backup_dps - relief_dps - pilot_dps - servo_dps) / supply_capacitance -
        supply_inflow * supply_capacitance_slope / (supply_capacitance * supply_capacitance);
    J[kSupplyPressure][kBrakePressure] = -(from_supply ? servo_dpb : zero) / supply_capacitance;
    J[kSupplyPressure][kSpoolPosition] = -(from_supply ? servo_dxv : zero) / supply_capacitance;
    J[kSupplyPressure][kSwashFraction] = pump_flow_deps / supply_capacitance;
    J[kBrakePressure][kSupplyPressure] = servo_dps / brake_capacitance;
    J[kBrakePressure][kBrakePressure] =
        (servo_dpb - p.actuator.leak_m3pspa) / brake_capacitance -
        brake_inflow * brake_capacitance_slope / (brake_capacitance * brake_capacitance);
    J[kBrakePressure][kSpoolPosition] = servo_dxv / brake_capacitance;
    const T spool_raw = spool_demand(p.servo, u.pressure_command_pa, p_b);
    J[kSpoolPosition][kBrakePressure] = lanes::select<T>(
        spool_raw > -1.0 && spool_raw < 1.0,
        -p.servo.feedback_gain / (p.servo.feedback_reference_pa * p.servo.time_constant_s), 0.0);
    J[kSpoolPosition][kSpoolPosition] = -1.0 / p.servo.time_constant_s;
    J[kSwashFraction][kSupplyPressure] = compensator_slope(p.pump, p_s) / p.pump.swash_time_constant_s;
    J[kSwashFraction][kSwashFraction] = -1.0 / p.pump.swash_time_constant_s;
    return rates;
}

/// ∂(dy/dt)/∂y at (p, y, u) in closed form (plant_rates with its Jacobian).
template <class T>
void plant_jacobian(const PlantOf<T>& p, const StateOf<T>& y, const PlantInputsOf<T>& u, MatrixOf<T>& J) {
    PlantOutputsOf<T> unused;
    plant_rates(p, y, u, unused, &J);
}

/// The landing's plant as the integrator sees it: y' = f(y) with the inputs held, and
/// its Jacobian in closed form.
template <class T>
struct PlantProblem {
    const PlantOf<T>& plant;
    const PlantInputsOf<T>& inputs;

    StateOf<T> rates(const StateOf<T>& y) const {
        PlantOutputsOf<T> unused;
        return plant_rates(plant, y, inputs, unused);
    }
    /// Whether jacobian() costs right-hand-side evaluations (a finite-difference one does).
    static constexpr int kJacobianRhsEvaluations = 0;
    void jacobian(const StateOf<T>& y, const StateOf<T>& /*rates_at_y*/, MatrixOf<T>& J) const {
        plant_jacobian(plant, y, inputs, J);
    }
};

/// dy/dt at (p, y, u) of one landing; fills `out` with the intermediate quantities.
State plant_rates(const Parameters& p, const State& y, const PlantInputs& u, PlantOutputs& out);

/// dy/dt at (p, y, u).
inline State derivatives(const Parameters& p, const State& y, const PlantInputs& u) {
    PlantOutputs unused;
    return plant_rates(p, y, u, unused);
}

/// The intermediate quantities at (p, y, u).
inline PlantOutputs plant_outputs(const Parameters& p, const State& y, const PlantInputs& u) {
    PlantOutputs out;
    plant_rates(p, y, u, out);
    return out;
}

/// The state at touchdown (docs/model.md §1).
State initial_state(const Parameters& p);

/// A characteristic magnitude of each state, for error weights and Jacobian increments.
State state_scales(const Parameters& p);

}  // namespace isbs
