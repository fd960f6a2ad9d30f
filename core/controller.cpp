#include "controller.h"

#include <algorithm>

#include "lqr.h"
#include "tyre.h"

namespace isbs {

ControllerDesign design_controller(const Parameters& nominal) {
    // Slip-error dynamics as a double integrator on [z, e]: A = [[0,1],[0,0]], B = [0,1]ᵀ.
    Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    Q << nominal.controller.q1, 0, 0, nominal.controller.q2;
    R << nominal.controller.r;
    const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
    return ControllerDesign{nominal, K(0, 0), K(0, 1)};
}

ControllerCommand AntiSkidController::update(double time_s, double v_m, double omega_m) {
    const Parameters& nominal = design_.nominal;
    const ControllerParameters& c = nominal.controller;
    if (!braking_)
        braking_ = c.brake_start_time_s >= 0.0 ? time_s >= c.brake_start_time_s : v_m < c.brake_speed_mps;

    ControllerCommand command;
    command.braking = braking_;
    if (!braking_) return command;
    if (v_m < c.antiskid_off_speed_mps) {
        command.pressure_command_pa = c.hold_pressure_pa;
        return command;
    }
    command.antiskid_on = true;

    // Slip error and its clamped integral (z first, then u_d).
    const double R = nominal.wheel.radius_m;
    const double J = nominal.wheel.inertia_kgm2;
    const double slip = (v_m - omega_m * R) / v_m;
    const double error = slip - c.slip_ref;
    slip_error_integral_ = std::clamp(slip_error_integral_ + error * c.period_s, -c.integral_limit, c.integral_limit);

    // Feedback linearisation: ṡ = f + g (p_b − p_ret) on the nominal model.
    const double load_n = vertical_load_n(nominal, v_m);
    const double drag_n = dynamic_pressure_pa(nominal.env, v_m) * nominal.aircraft.drag_coefficient *
                          nominal.aircraft.wing_area_m2;
    const double friction_n = magic_formula(nominal.runway, std::max(slip, 0.0)) * load_n;
    const double decel_mps2 = -(friction_n + drag_n) / nominal.aircraft.mass_kg;
    const double f = -(R / (J * v_m)) * friction_n * R + (omega_m * R / (v_m * v_m)) * decel_mps2;
    const double g = (R / (J * v_m)) * nominal.brake.torque_gain_nmpa;

    const double u_d = -design_.k1 * slip_error_integral_ - design_.k2 * error;
    command.pressure_command_pa =
        std::clamp((u_d - f) / g + nominal.brake.return_pressure_pa, 0.0, c.pressure_command_max_pa);
    return command;
}

}  // namespace isbs
