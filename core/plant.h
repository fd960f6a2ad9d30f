#pragma once
// The plant: aircraft taxiing, tyre, brake and ISBS hydraulics (MODEL.md §2–4)
// as one pure function from (parameters, state, held inputs) to state rates.

#include "parameters.h"
#include "plant_modifiers.h"
#include "state.h"

namespace isbs {

/// What is held constant over one controller period (zero-order hold).
struct PlantInputs {
    double pressure_command_pa = 0.0;  ///< p_cmd to the servo-valve
    bool shutoff_open = false;         ///< the controller opened the shut-off valve
    PlantModifiers modifiers;          ///< faults and backup sources (none by default)
};

/// Intermediate quantities of one evaluation: forces, torques and flows.
struct PlantOutputs {
    double slip = 0;                   ///< s = (v − ωR)/max(v, floor)
    double vertical_load_n = 0;
    double friction_force_n = 0;       ///< F_f = μ(s) F_v
    double drag_force_n = 0;
    double rolling_moment_nm = 0;      ///< M_r tanh(ω/ω_ε), as it acts on the wheel
    double brake_torque_nm = 0;
    double pump_shaft_torque_nm = 0;   ///< T_pump (the wheel sees i·T_pump)
    double pump_flow_m3ps = 0;
    double relief_flow_m3ps = 0;       ///< security valve, plus any stuck-open leak
    double backup_flow_m3ps = 0;       ///< motor or central line into the supply node
    double pilot_leak_m3ps = 0;
    double servo_flow_m3ps = 0;
    double brake_leak_m3ps = 0;
};

/// dy/dt at (p, y, u); fills `out` with the intermediate quantities.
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

/// The state at touchdown (MODEL.md §1).
State initial_state(const Parameters& p);

/// A characteristic magnitude of each state, for error weights and Jacobian increments.
State state_scales(const Parameters& p);

}  // namespace isbs
