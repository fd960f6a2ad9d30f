#pragma once
// What faults and backup sources may change in the plant (ARCHITECTURE.md, the
// core → faults seam): plain switches, multipliers and extra flows that the plant
// reads each controller period. core fills none of it itself and names no fault.

namespace isbs {

/// An electric motor driving its own pump into the supply node:
/// Q = min(Q_max, η P_max / max(p_s, p_floor)) · ε_ss(p_s).
template <class Real = double>
struct MotorSourceOf {
    Real power_max_w{};
    Real flow_max_m3ps{};
    Real efficiency{};

    bool operator==(const MotorSourceOf&) const = default;
};
using MotorSource = MotorSourceOf<>;

/// The aircraft central hydraulic line through a selector valve:
/// Q = K_line · max(0, sqrt_ε(p_central − p_s)).
template <class Real = double>
struct CentralSourceOf {
    Real supply_pressure_pa{};
    Real line_gain_m3pssqrtpa{};

    bool operator==(const CentralSourceOf&) const = default;
};
using CentralSource = CentralSourceOf<>;

struct PlantModifiers {
    bool pump_drive_intact = true;            ///< false: the ISBS pump delivers no flow and takes no torque
    double pilot_leak_factor = 1.0;           ///< C_pilot multiplier (servo wear)
    double extra_supply_leak_m3pspa = 0.0;    ///< extra flow to tank K p_s (a stuck-open relief valve)
    bool servo_supply_blocked = false;        ///< no oil reaches the servo-valve, whatever the shut-off command
    bool motor_on = false;                    ///< `motor` delivers into the supply node
    MotorSource motor;
    bool central_connected = false;           ///< `central` delivers into the supply node
    CentralSource central;

    bool operator==(const PlantModifiers&) const = default;
};

}  // namespace isbs
