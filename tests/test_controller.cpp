// The anti-skid controller (docs/model.md §6): LQR gains from the Riccati equation,
// braking start, anti-skid cut-off, and the feedback-linearising command.

#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/LU>

#include "controller.h"
#include "lqr.h"
#include "parameter_table.h"
#include "tyre.h"

using namespace isbs;

TEST_CASE("LQR gains for the default weights are K = [400, 40]", "[controller][lqr]") {
    const ControllerDesign design = design_controller(default_parameters());
    CHECK(design.k1 == Approx(400).epsilon(1e-9));
    CHECK(design.k2 == Approx(40).epsilon(1e-9));
}

TEST_CASE("the Riccati solution satisfies the equation and the double-integrator closed form", "[controller][lqr]") {
    Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    Q << 10, 0, 0, 3;
    R << 0.5;
    const Eigen::MatrixXd P = solve_care(A, B, Q, R);
    const Eigen::MatrixXd residual = A.transpose() * P + P * A - P * B * R.inverse() * B.transpose() * P + Q;
    CHECK(residual.norm() < 1e-9 * Q.norm());
    const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
    // Double integrator: k1 = √(q1/r), k2 = √((q2 + 2√(q1 r))/r).
    CHECK(K(0, 0) == Approx(std::sqrt(10 / 0.5)));
    CHECK(K(0, 1) == Approx(std::sqrt((3 + 2 * std::sqrt(10 * 0.5)) / 0.5)));
    // Closed loop is stable.
    const Eigen::MatrixXd closed = A - B * K;
    CHECK(closed.trace() < 0);
    CHECK(closed.determinant() > 0);
}

TEST_CASE("no command before braking; braking starts below v_brake and stays on", "[controller]") {
    const ControllerDesign design = design_controller(default_parameters());
    AntiSkidController controller(design);
    const double R = design.nominal.wheel.radius_m;
    ControllerCommand c = controller.update(0.0, 80.0, 80.0 / R);
    CHECK_FALSE(c.braking);
    CHECK(c.pressure_command_pa == 0.0);
    c = controller.update(0.005, 74.9, 74.9 * 0.85 / R);
    CHECK(c.braking);
    CHECK(c.antiskid_on);
    c = controller.update(0.010, 76.0, 76.0 * 0.85 / R);  // a speed reading back above v_brake
    CHECK(c.braking);
}

TEST_CASE("a fixed braking start time overrides the speed rule", "[controller]") {
    Parameters p = default_parameters();
    p.controller.brake_start_time_s = 3.0;
    const ControllerDesign design = design_controller(p);
    AntiSkidController controller(design);
    CHECK_FALSE(controller.update(2.995, 60.0, 60.0 / p.wheel.radius_m).braking);
    CHECK(controller.update(3.0, 80.0, 80.0 / p.wheel.radius_m).braking);
}

TEST_CASE("below v_antiskid_off the command is p_hold", "[controller]") {
    const ControllerDesign design = design_controller(default_parameters());
    AntiSkidController controller(design);
    const ControllerCommand c = controller.update(0.0, 1.9, 0.0);
    CHECK(c.braking);
    CHECK_FALSE(c.antiskid_on);
    CHECK(c.pressure_command_pa == design.nominal.controller.hold_pressure_pa);
}

TEST_CASE("at the slip target the command holds the slip steady on the nominal model", "[controller]") {
    const Parameters p = default_parameters();
    const ControllerDesign design = design_controller(p);
    AntiSkidController controller(design);
    const double v = 40.0, s = p.controller.slip_ref;
    const double R = p.wheel.radius_m, J = p.wheel.inertia_kgm2;
    const double omega = v * (1 - s) / R;
    const ControllerCommand c = controller.update(0.0, v, omega);

    // ṡ = 0 needs ω'/ω = v'/v, so J ω v'/v = F_f R − T_b: T_b = F_f R − J ω v'/v.
    const double friction_n = magic_formula(p.runway, s) * vertical_load_n(p, v);
    const double drag_n = dynamic_pressure_pa(p.env, v) * p.aircraft.drag_coefficient * p.aircraft.wing_area_m2;
    const double v_dot = -(friction_n + drag_n) / p.aircraft.mass_kg;
    const double torque_nm = friction_n * R - J * omega * v_dot / v;
    CHECK(c.pressure_command_pa ==
          Approx(p.brake.return_pressure_pa + torque_nm / p.brake.torque_gain_nmpa).epsilon(1e-9));
}

TEST_CASE("more slip than the target lowers the command; the command stays within [0, p_cmd_max]", "[controller]") {
    const Parameters p = default_parameters();
    const ControllerDesign design = design_controller(p);
    const double v = 40.0, R = p.wheel.radius_m;
    double previous = 1e300;
    for (const double slip : {0.0, 0.1, 0.15, 0.2, 0.4, 0.9}) {
        AntiSkidController controller(design);
        const double command = controller.update(0.0, v, v * (1 - slip) / R).pressure_command_pa;
        CHECK(command <= previous);
        CHECK(command >= 0.0);
        CHECK(command <= p.controller.pressure_command_max_pa);
        previous = command;
    }
    AntiSkidController locked(design);
    CHECK(locked.update(0.0, v, 0.0).pressure_command_pa == 0.0);
}
