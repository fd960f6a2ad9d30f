#include "landing_metrics.h"

#include <algorithm>

#include "hydraulics.h"
#include "tyre.h"

namespace isbs {
namespace {

void keep_min(std::optional<double>& slot, double value) { slot = slot ? std::min(*slot, value) : value; }
void keep_max(std::optional<double>& slot, double value) { slot = slot ? std::max(*slot, value) : value; }

/// Median of the samples (reorders them; allocates nothing).
double median(std::vector<double>& samples) {
    const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
    std::nth_element(samples.begin(), middle, samples.end());
    const double upper = *middle;
    if (samples.size() % 2 == 1) return upper;
    return 0.5 * (upper + *std::max_element(samples.begin(), middle));
}

}  // namespace

LandingMetrics::LandingMetrics(const Parameters& plant, const MetricParameters& definitions, double period_s,
                               std::vector<double>& brake_pressure_samples)
    : plant_(plant),
      definitions_(definitions), brake_pressure_samples_(brake_pressure_samples), period_s_(period_s) {
    brake_pressure_samples_.clear();
}

void LandingMetrics::keep_pump_torque(const State& y) {
    partial_.pump_torque_max_nm = std::max(partial_.pump_torque_max_nm,
                                           pump_shaft_torque_nm(plant_.pump, y[kSwashFraction], y[kSupplyPressure]));
}

void LandingMetrics::sample_state(double time_s, const State& y, bool pump_drove_period) {
    const double p_s = y[kSupplyPressure];
    const double p_b = y[kBrakePressure];
    const double eps = y[kSwashFraction];
    // The trapezoid over the period that ends here, both ends under that period's inputs.
    const double intact_pump_power_w = pump_flow_m3ps(plant_.pump, eps, y[kWheelSpeed]) * p_s;
    const bool period_ended = time_s > 0;
    if (period_ended && pump_drove_period)
        partial_.pump_energy_j += 0.5 * (last_intact_pump_power_w_ + intact_pump_power_w) * (time_s - last_time_s_);
    last_intact_pump_power_w_ = intact_pump_power_w;

    partial_.supply_pressure_peak_pa = std::max(partial_.supply_pressure_peak_pa, p_s);
    partial_.brake_pressure_max_pa = std::max(partial_.brake_pressure_max_pa, p_b);
    if (period_ended && pump_drove_period) keep_pump_torque(y);
    if (braking_) keep_min(partial_.supply_pressure_min_braking_pa, p_s);
    last_time_s_ = time_s;
    last_distance_m_ = y[kDistance];
    last_supply_pa_ = p_s;
}

void LandingMetrics::sample_command(double time_s, const State& y, const ControllerCommand& command,
                                    bool pump_drives_period) {
    if (pump_drives_period) keep_pump_torque(y);
    if (command.braking && !braking_) {
        braking_ = true;
        partial_.brake_start_time_s = time_s;
        brake_start_distance_m_ = y[kDistance];
        keep_min(partial_.supply_pressure_min_braking_pa, y[kSupplyPressure]);
    }
    if (braking_ && !partial_.accumulator_supply_speed_mps &&
        y[kGroundSpeed] < definitions_.accumulator_supply_max_speed_mps &&
        y[kSupplyPressure] < definitions_.accumulator_supply_pressure_pa)
        partial_.accumulator_supply_speed_mps = y[kGroundSpeed];
    if (!command.antiskid_on) return;

    const double slip = slip_ratio(plant_, y[kGroundSpeed], y[kWheelSpeed]);
    ++antiskid_ticks_;
    slip_sum_ += slip;
    keep_max(partial_.slip_max, slip);
    if (slip >= definitions_.lock_slip) ++locked_ticks_;
    keep_min(partial_.brake_pressure_min_antiskid_pa, y[kBrakePressure]);
    brake_pressure_samples_.push_back(y[kBrakePressure]);
}

void LandingMetrics::finish(LandingResult& result) {
    const LandingStatus status = result.status;
    const bool stopped = result.stopped;
    const IntegratorStats integrator = result.integrator;
    result = partial_;
    result.status = status;
    result.stopped = stopped;
    result.integrator = integrator;
    result.stop_time_s = last_time_s_;
    result.stop_distance_m = last_distance_m_;
    result.supply_pressure_at_stop_pa = last_supply_pa_;
    if (result.brake_start_time_s) {
        result.brake_time_s = last_time_s_ - *result.brake_start_time_s;
        result.brake_distance_m = last_distance_m_ - brake_start_distance_m_;
    }
    if (antiskid_ticks_ > 0) {
        result.slip_mean = slip_sum_ / static_cast<double>(antiskid_ticks_);
        result.brake_pressure_median_pa = median(brake_pressure_samples_);
    }
    result.wheel_lock_time_s = static_cast<double>(locked_ticks_) * period_s_;
}

}  // namespace isbs
