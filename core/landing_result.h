#pragma once
// The outcome of one landing roll: the per-landing numbers every report, table and
// `isbs simulate --json` show (docs/model.md §8 defines them).

#include <optional>
#include <string_view>

#include "rosenbrock.h"

namespace isbs {

/// ok: stopped; not_stopped: still rolling at run.t_max; overrun: passed run.x_max;
/// numerical_failure: the integration failed.
enum class LandingStatus { ok, not_stopped, numerical_failure, overrun };

std::string_view status_name(LandingStatus status);

struct LandingResult {
    LandingStatus status = LandingStatus::ok;
    bool stopped = false;
    double stop_time_s = 0;                   ///< tick of the stop, or of the end when not stopped
    double stop_distance_m = 0;               ///< from touchdown
    std::optional<double> brake_start_time_s;
    std::optional<double> brake_time_s;       ///< from the start of braking to the stop (or end)
    std::optional<double> brake_distance_m;
    double supply_pressure_peak_pa = 0;
    double supply_pressure_at_stop_pa = 0;    ///< at the last tick
    std::optional<double> supply_pressure_min_braking_pa;
    std::optional<double> brake_pressure_median_pa;   ///< while anti-skid is on
    double brake_pressure_max_pa = 0;
    std::optional<double> brake_pressure_min_antiskid_pa;
    std::optional<double> slip_mean;          ///< true slip, while anti-skid is on
    std::optional<double> slip_max;
    double wheel_lock_time_s = 0;             ///< anti-skid on and slip ≥ metrics.lock_slip
    double pump_torque_max_nm = 0;            ///< shaft torque T_pump
    std::optional<double> accumulator_supply_speed_mps;
    double pump_energy_j = 0;                 ///< ∫ Q_p p_s dt from touchdown
    IntegratorStats integrator;
};

}  // namespace isbs
