#pragma once
// The anti-skid controller (docs/model.md §6): feedback linearisation of the slip
// dynamics plus LQR on [z, e], discrete at T_s with zero-order hold.
//
// It holds its own *nominal* copy of the parameters (the scenario's, never the
// plant's sampled or faulted values) and sees only sensed signals.

#include "lanes.h"
#include "parameters.h"
#include "tyre.h"

namespace isbs {

/// What the controller sends to the plant for the next period (per lane for SIMD lanes).
template <class T>
struct ControllerCommandOf {
    T pressure_command_pa{};
    lanes::Mask<T> braking{};      ///< shut-off valve open (it stays open once braking started)
    lanes::Mask<T> antiskid_on{};  ///< braking and sensed speed ≥ v_antiskid_off
};
using ControllerCommand = ControllerCommandOf<double>;

/// The controller's nominal model and its LQR gains u_d = −k1 z − k2 e, computed
/// once per scenario (set-up; allocates).
struct ControllerDesign {
    Parameters nominal;
    double k1 = 0.0;  ///< gain on the slip-error integral z
    double k2 = 0.0;  ///< gain on the slip error e
};

/// Solves the Riccati equation for Q = diag(q1, q2), R = r of `nominal`.
ControllerDesign design_controller(const Parameters& nominal);

/// The controller of one landing (T = double) or of W landings in SIMD lanes, all
/// with the same design; each lane keeps its own integral and braking latch.
template <class T>
class AntiSkidControllerOf {
public:
    using Mask = lanes::Mask<T>;

    explicit AntiSkidControllerOf(const ControllerDesign& design) : design_(design) {}

    /// One tick: sensed ground speed v_m [m/s] and wheel speed ω_m [rad/s] at tick
    /// time t [s] → the command held until the next tick.
    ControllerCommandOf<T> update(const T& time_s, const T& sensed_ground_speed_mps, const T& sensed_wheel_speed_radps);

    /// A new landing starts in these lanes.
    void reset(const Mask& where) {
        slip_error_integral_ = lanes::select<T>(where, 0.0, slip_error_integral_);
        braking_ = braking_ && !where;
    }

private:
    const ControllerDesign& design_;
    T slip_error_integral_ = lanes::splat<T>(0.0);  ///< z [s]
    Mask braking_ = lanes::splat<T>(0.0) != 0.0;
};
using AntiSkidController = AntiSkidControllerOf<double>;

/// Braking starts at brake_start_time_s (≥ 0) or once v_m < brake_speed; anti-skid acts
/// while v_m ≥ antiskid_off_speed, else the hold pressure. The slip error e = s − s_ref,
/// its clamped integral z, and feedback linearisation of ṡ = f + g (p_b − p_ret) on the
/// nominal model give p_cmd = clamp((u_d − f)/g + p_ret, 0, p_max), u_d = −k1 z − k2 e.
template <class T>
ControllerCommandOf<T> AntiSkidControllerOf<T>::update(const T& time_s, const T& v_m, const T& omega_m) {
    const Parameters& nominal = design_.nominal;
    const ControllerParameters& c = nominal.controller;
    if (c.brake_start_time_s >= 0.0)
        braking_ = braking_ || time_s >= c.brake_start_time_s;
    else
        braking_ = braking_ || v_m < c.brake_speed_mps;
    const Mask antiskid = braking_ && !(v_m < c.antiskid_off_speed_mps);

    // Slip error and its clamped integral (z first, then u_d).
    const double R = nominal.wheel.radius_m;
    const double J = nominal.wheel.inertia_kgm2;
    const T slip = (v_m - omega_m * R) / v_m;
    const T error = slip - c.slip_ref;
    slip_error_integral_ = lanes::select<T>(
        antiskid, lanes::clamp(slip_error_integral_ + error * c.period_s, -c.integral_limit, c.integral_limit),
        slip_error_integral_);

    // Feedback linearisation: ṡ = f + g (p_b − p_ret) on the nominal model.
    const T load_n = vertical_load_n(nominal, v_m);
    const T drag_n = dynamic_pressure_pa(nominal.env, v_m) * nominal.aircraft.drag_coefficient *
                     nominal.aircraft.wing_area_m2;
    const T friction_n = magic_formula(nominal.runway, lanes::max(slip, 0.0)) * load_n;
    const T decel_mps2 = -(friction_n + drag_n) / nominal.aircraft.mass_kg;
    const T f = -(R / (J * v_m)) * friction_n * R + (omega_m * R / (v_m * v_m)) * decel_mps2;
    const T g = (R / (J * v_m)) * nominal.brake.torque_gain_nmpa;

    const T u_d = -design_.k1 * slip_error_integral_ - design_.k2 * error;
    const T antiskid_command =
        lanes::clamp((u_d - f) / g + nominal.brake.return_pressure_pa, 0.0, c.pressure_command_max_pa);
    ControllerCommandOf<T> command;
    command.braking = braking_;
    command.antiskid_on = antiskid;
    command.pressure_command_pa =
        lanes::select<T>(antiskid, antiskid_command, lanes::select<T>(braking_, c.hold_pressure_pa, 0.0));
    return command;
}

}  // namespace isbs
