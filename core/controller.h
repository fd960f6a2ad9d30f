#pragma once
// The anti-skid controller (MODEL.md §6): feedback linearisation of the slip
// dynamics plus LQR on [z, e], discrete at T_s with zero-order hold.
//
// It holds its own *nominal* copy of the parameters (the scenario's, never the
// plant's sampled or faulted values) and sees only sensed signals.

#include "parameters.h"

namespace isbs {

/// What the controller sends to the plant for the next period.
struct ControllerCommand {
    double pressure_command_pa = 0.0;
    bool braking = false;     ///< shut-off valve open (it stays open once braking started)
    bool antiskid_on = false; ///< braking and sensed speed ≥ v_antiskid_off
};

/// The controller's nominal model and its LQR gains u_d = −k1 z − k2 e, computed
/// once per scenario (set-up; allocates).
struct ControllerDesign {
    Parameters nominal;
    double k1 = 0.0;  ///< gain on the slip-error integral z
    double k2 = 0.0;  ///< gain on the slip error e
};

/// Solves the Riccati equation for Q = diag(q1, q2), R = r of `nominal`.
ControllerDesign design_controller(const Parameters& nominal);

class AntiSkidController {
public:
    explicit AntiSkidController(const ControllerDesign& design) : design_(design) {}

    /// One tick: sensed ground speed v_m [m/s] and wheel speed ω_m [rad/s] at tick
    /// time t [s] → the command held until the next tick.
    ControllerCommand update(double time_s, double sensed_ground_speed_mps, double sensed_wheel_speed_radps);

private:
    const ControllerDesign& design_;
    double slip_error_integral_ = 0.0;  ///< z [s]
    bool braking_ = false;
};

}  // namespace isbs
