#pragma once
// The ISBS sizing method (docs/model.md §11, paper §3 Eqs. 1–4): pump displacement and
// accumulator volume for a parameter set, under uniform deceleration from v0 to 0
// in T, ω(t) = ω0 (1 − t/T).

#include "parameters.h"

namespace isbs {

struct SizingResult {
    double initial_wheel_speed_radps;   ///< ω0 = v0 / R
    double leakage_flow_m3ps;           ///< Q_c = C_pilot p_set
    double required_flow_m3ps;          ///< Q_f = Q_b + Q_c
    double initial_pump_flow_m3ps;      ///< Q_s(0) = η_v D_p i ω0 / 2π, with the set's D_p
    double min_displacement_m3prev;     ///< Eq. 3: ∫Q_s dt ≥ Q_f T  ⇔  D_p ≥ 4π Q_f / (η_v i ω0)
    double deficit_start_time_s;        ///< t_a: Q_s(t_a) = Q_f
    double deficit_volume_m3;           ///< Eq. 4: area C = ∫_{t_a}^T (Q_f − Q_s) dt
    double gas_volume_factor;           ///< (p0/p_min)^(1/κ) − (p0/p_max)^(1/κ), p_max = p_set
    double min_gas_volume_m3;           ///< V0 ≥ area C / gas_volume_factor
    bool displacement_ok;
    bool gas_volume_ok;
};

/// Sizes pump and accumulator for `p`; throws InputError when the pressures make
/// the gas law unusable (p0 > p_min or p_min ≥ p_set).
SizingResult size_isbs(const Parameters& p);

}  // namespace isbs
