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

    /// The state at tick time t, before the tick's command is known.
    void sample_state(double time_s, const State& y);
    /// The tick's command (ticks where the run goes on).
    void sample_command(double time_s, const State& y, const ControllerCommand& command);
    /// Fills `result` from the samples; the last sampled state is the end of the run.
    void finish(LandingResult& result);

private:
    const Parameters& plant_;
    MetricParameters definitions_;
    std::vector<double>& brake_pressure_samples_;
    double period_s_;
    double last_time_s_ = 0, last_distance_m_ = 0, last_supply_pa_ = 0;
    double last_pump_power_w_ = 0;
    bool braking_ = false;
    double brake_start_distance_m_ = 0;
    double slip_sum_ = 0;
    long antiskid_ticks_ = 0;
    long locked_ticks_ = 0;
    LandingResult partial_;
};

}  // namespace isbs
