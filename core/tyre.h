#pragma once
// Tyre–runway friction (MODEL.md §2): the magic formula, shared by the plant and
// the controller's nominal model.

#include <cmath>

#include "elementary.h"
#include "parameters.h"

namespace isbs {

/// μ(s) = D sin(C atan(B s − E (B s − atan(B s)))), with the portable atan and sin
/// of elementary.h (the same bits on every machine, whatever its C library).
inline double magic_formula(const TyreRunway& c, double slip) {
    const double bs = c.B * slip;
    return c.D * elementary::sin(c.C * elementary::atan(bs - c.E * (bs - elementary::atan(bs))));
}

/// Aerodynamic dynamic pressure q = ½ ρ v² [Pa].
inline double dynamic_pressure_pa(const Environment& env, double speed_mps) {
    return 0.5 * env.air_density_kgpm3 * speed_mps * speed_mps;
}

/// Vertical tyre load: the fixed load where the scenario has one, else max(0, M g − q C_L S) [N].
inline double vertical_load_n(const Parameters& p, double speed_mps) {
    if (p.aircraft.fixed_load_n > 0) return p.aircraft.fixed_load_n;
    const double lift_n = dynamic_pressure_pa(p.env, speed_mps) * p.aircraft.lift_coefficient * p.aircraft.wing_area_m2;
    return std::fmax(0.0, p.aircraft.mass_kg * p.env.gravity_mps2 - lift_n);
}

/// Slip ratio s = (v − ωR) / max(v, floor), braking positive.
inline double slip_ratio(const Parameters& p, double ground_speed_mps, double wheel_speed_radps) {
    return (ground_speed_mps - wheel_speed_radps * p.wheel.radius_m) /
           std::fmax(ground_speed_mps, p.wheel.slip_speed_floor_mps);
}

}  // namespace isbs
