#include "stop_distance_bound.h"

#include <cmath>

namespace isbs {

double stop_distance_lower_bound_m(const Parameters& plant) {
    const double v0 = plant.run.touchdown_speed_mps;
    const double v_stop = std::fmax(0.0, plant.run.stop_speed_mps);
    if (plant.run.hold_speed_time_s > 0 || v0 <= v_stop) return 0.0;
    const double load_max_n = plant.aircraft.fixed_load_n > 0 ? plant.aircraft.fixed_load_n
                                                              : plant.aircraft.mass_kg * plant.env.gravity_mps2;
    const double friction_max_n = std::fabs(plant.runway.D) * load_max_n;
    const double k = 0.5 * plant.env.air_density_kgpm3 * std::fabs(plant.aircraft.drag_coefficient) *
                     plant.aircraft.wing_area_m2;
    const double mass_kg = plant.aircraft.mass_kg;
    if (!(friction_max_n > 0)) return 0.0;
    // Relative drag term small: the k → 0 limit (log1p keeps the ratio exact as k shrinks).
    if (k * v0 * v0 < 1e-12 * friction_max_n) return mass_kg * (v0 * v0 - v_stop * v_stop) / (2.0 * friction_max_n);
    const double ratio_minus_one = k * (v0 * v0 - v_stop * v_stop) / (friction_max_n + k * v_stop * v_stop);
    return mass_kg / (2.0 * k) * std::log1p(ratio_minus_one);
}

}  // namespace isbs
