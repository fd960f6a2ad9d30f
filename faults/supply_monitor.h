#pragma once
// The supply-pressure monitor (docs/faults.md, "Redundancy configurations"). Armed from monitor.t_arm after
// braking starts and only while the sensed ground speed is ≥ monitor.v_min; while
// armed, p_s < monitor.p_low at every tick for monitor.t_detect declares the ISBS
// source lost — once, for the rest of the landing. Its pressure sensor is healthy.

#include <optional>

#include "parameters.h"

namespace isbs {

class SupplyMonitor {
public:
    explicit SupplyMonitor(const MonitorParameters& parameters) : parameters_(parameters) {}

    /// One tick: time t, true supply pressure, sensed ground speed, braking or not.
    void update(double time_s, double supply_pa, double sensed_ground_speed_mps, bool braking);

    /// When it tripped, if it did.
    std::optional<double> trip_time_s() const { return trip_time_s_; }

private:
    MonitorParameters parameters_;
    std::optional<double> brake_start_s_;
    std::optional<double> low_since_s_;   ///< first tick of the current run of armed low readings
    std::optional<double> trip_time_s_;
};

}  // namespace isbs
