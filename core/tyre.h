#pragma once
// Tyre–runway friction (docs/model.md §2): the magic formula, shared by the plant and
// the controller's nominal model. Each law is generic over the number type (a
// double, or SIMD lanes of W landings: lanes.h) and over the parameter struct
// (Parameters or PlantOf<T>, which name their fields alike).

#include "elementary.h"
#include "lanes.h"
#include "parameters.h"

namespace isbs {

/// μ(s) = D sin(C atan(B s − E (B s − atan(B s)))), with the portable atan and sin
/// of elementary.h (the same bits on every machine, whatever its C library).
template <class R, class T>
inline T magic_formula(const TyreRunwayOf<R>& c, const T& slip) {
    const T bs = c.B * slip;
    return c.D * elementary::sin(c.C * elementary::atan(bs - c.E * (bs - elementary::atan(bs))));
}

/// μ(s) as magic_formula, and `slope` = dμ/ds = D C cos(C atan φ) φ'(s) / (1 + φ²),
/// φ = B s − E (B s − atan(B s)), φ' = B − E (B − B / (1 + (B s)²)); cos θ as sin(θ + π/2).
template <class R, class T>
inline T magic_formula(const TyreRunwayOf<R>& c, const T& slip, T& slope) {
    const T bs = c.B * slip;
    const T phi = bs - c.E * (bs - elementary::atan(bs));
    const T angle = c.C * elementary::atan(phi);
    const T dphi = c.B - c.E * (c.B - c.B / (1.0 + bs * bs));
    slope = c.D * c.C * elementary::sin(angle + 0x1.921fb54442d18p+0) * dphi / (1.0 + phi * phi);
    return c.D * elementary::sin(angle);
}

/// Aerodynamic dynamic pressure q = ½ ρ v² [Pa].
template <class E, class T>
inline T dynamic_pressure_pa(const E& env, const T& speed_mps) {
    return 0.5 * env.air_density_kgpm3 * speed_mps * speed_mps;
}

/// Vertical tyre load: the fixed load where the scenario has one, else max(0, M g − q C_L S) [N].
template <class P, class T>
inline T vertical_load_n(const P& p, const T& speed_mps) {
    const T lift_n = dynamic_pressure_pa(p.env, speed_mps) * p.aircraft.lift_coefficient * p.aircraft.wing_area_m2;
    const T free_load_n = lanes::max(0.0, p.aircraft.mass_kg * p.env.gravity_mps2 - lift_n);
    return lanes::select<T>(p.aircraft.fixed_load_n > 0.0, p.aircraft.fixed_load_n, free_load_n);
}

/// Slip ratio s = (v − ωR) / max(v, floor), braking positive.
template <class P, class T>
inline T slip_ratio(const P& p, const T& ground_speed_mps, const T& wheel_speed_radps) {
    return (ground_speed_mps - wheel_speed_radps * p.wheel.radius_m) /
           lanes::max(ground_speed_mps, p.wheel.slip_speed_floor_mps);
}

}  // namespace isbs
