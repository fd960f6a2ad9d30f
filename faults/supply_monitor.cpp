#include "supply_monitor.h"

namespace isbs {

void SupplyMonitor::update(double time_s, double supply_pa, double sensed_ground_speed_mps, bool braking) {
    if (trip_time_s_) return;
    if (braking && !brake_start_s_) brake_start_s_ = time_s;
    const bool armed = brake_start_s_ && time_s >= *brake_start_s_ + parameters_.arm_time_s - 1e-9 &&
                       sensed_ground_speed_mps >= parameters_.min_speed_mps;
    if (!armed || !(supply_pa < parameters_.low_pressure_pa)) {
        low_since_s_.reset();
        return;
    }
    if (!low_since_s_) low_since_s_ = time_s;
    if (time_s - *low_since_s_ >= parameters_.detect_time_s - 1e-9) trip_time_s_ = time_s;
}

}  // namespace isbs
