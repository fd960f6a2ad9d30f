#pragma once
// Per-landing metrics sampled at controller ticks (docs/model.md §8 defines them).

#include <vector>

#include "controller.h"
#include "landing_result.h"
#include "parameters.h"
#include "plant.h"

namespace isbs {

class LandingMetrics {
public:
    /// `brake_pressure_samples` is reused storage; it must have capacity for every tick.
    LandingMetrics(const Parameters& plant, const MetricParameters& definitions, double period_s,
                   std::vector<double>& brake_pressure_samples);

    /// The state at tick time t, before the tick's command is known; `pump_drove_period`:
    /// whether the pump was driven over the period that ends at t (its held inputs). A
    /// sheared pump delivers no flow and takes no torque: Q_p p_s and T_pump are 0 there.
    void sample_state(double time_s, const State& y, bool pump_drove_period);
    /// The tick's command (ticks where the run goes on); `pump_drives_period`: whether the
    /// pump is driven over the period that starts at t (the inputs now held).
    void sample_command(double time_s, const State& y, const ControllerCommand& command, bool pump_drives_period);
    /// Fills `result` from the samples; the last sampled state is the end of the run.
    void finish(LandingResult& result);

private:
    /// T_pump at state y (the torque at a tick, at the end or the start of a driven period).
    void keep_pump_torque(const State& y);

    const Parameters& plant_;
    MetricParameters definitions_;
    std::vector<double>& brake_pressure_samples_;
    double period_s_;
    double last_time_s_ = 0, last_distance_m_ = 0, last_supply_pa_ = 0;
    double last_intact_pump_power_w_ = 0;  ///< Q_p p_s of the intact pump law at the last sample
    bool braking_ = false;
    double brake_start_distance_m_ = 0;
    double slip_sum_ = 0;
    long antiskid_ticks_ = 0;
    long locked_ticks_ = 0;
    LandingResult partial_;
};

}  // namespace isbs
