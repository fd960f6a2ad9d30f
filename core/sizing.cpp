#include "sizing.h"

#include <cmath>
#include <numbers>

#include "input_error.h"

namespace isbs {

SizingResult size_isbs(const Parameters& p) {
    const double p_max = p.pump.set_pressure_pa;
    const double p_min = p.sizing.min_pressure_pa;
    const double p0 = p.accumulator.precharge_pa;
    if (!(p_min < p_max))
        throw InputError({"", 0, "sizing.p_min"}, "must be below pump.p_set for the accumulator to deliver oil");
    if (p0 > p_min)
        throw InputError({"", 0, "accumulator.precharge"}, "must not exceed sizing.p_min (the gas would not expand)");

    SizingResult r{};
    const double T = p.sizing.stop_time_s;
    r.initial_wheel_speed_radps = p.run.touchdown_speed_mps / p.wheel.radius_m;
    r.leakage_flow_m3ps = p.servo.pilot_leak_m3pspa * p_max;
    r.required_flow_m3ps = p.sizing.brake_flow_m3ps + r.leakage_flow_m3ps;
    const double flow_per_displacement =
        p.pump.eta_volumetric * p.pump.gear_ratio * r.initial_wheel_speed_radps / (2.0 * std::numbers::pi);
    r.initial_pump_flow_m3ps = flow_per_displacement * p.pump.displacement_m3prev;

    // Eq. 3: area A = Q_s(0) T / 2 must be at least area B = Q_f T.
    r.min_displacement_m3prev = 2.0 * r.required_flow_m3ps / flow_per_displacement;

    // Eq. 4: from t_a on the pump falls short; the accumulator covers area C.
    const double Qs0 = r.initial_pump_flow_m3ps;
    const double Qf = r.required_flow_m3ps;
    if (Qs0 > Qf) {
        r.deficit_start_time_s = T * (1.0 - Qf / Qs0);
        r.deficit_volume_m3 = 0.5 * Qf * (T - r.deficit_start_time_s);
    } else {
        r.deficit_start_time_s = 0.0;
        r.deficit_volume_m3 = Qf * T - 0.5 * Qs0 * T;
    }

    // Gas law p V^κ = p0 V0^κ: the oil delivered between p_max and p_min per unit V0.
    const double inverse_kappa = 1.0 / p.accumulator.polytropic_exponent;
    r.gas_volume_factor = std::pow(p0 / p_min, inverse_kappa) - std::pow(p0 / p_max, inverse_kappa);
    r.min_gas_volume_m3 = r.deficit_volume_m3 / r.gas_volume_factor;

    r.displacement_ok = p.pump.displacement_m3prev >= r.min_displacement_m3prev;
    r.gas_volume_ok = p.accumulator.gas_volume_m3 >= r.min_gas_volume_m3;
    return r;
}

}  // namespace isbs
