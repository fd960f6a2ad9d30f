#include "landing_lane.h"

#include <cmath>

namespace isbs {

LandingLane::LandingLane(const Parameters& plant, const ControllerDesign& design, LandingWorkspace& workspace,
                         TickObserver* observer, LandingHooks* hooks)
    : plant_(plant),
      period_s_(design.nominal.controller.period_s),
      observer_(observer),
      hooks_(hooks),
      metrics_(plant, design.nominal.metrics, period_s_, workspace.brake_pressure_samples),
      y_(initial_state(plant)) {
    const auto max_ticks = static_cast<std::size_t>(std::ceil(plant.run.max_time_s / period_s_)) + 2;
    if (workspace.brake_pressure_samples.capacity() < max_ticks) workspace.brake_pressure_samples.reserve(max_ticks);
}

bool LandingLane::sense(SensedSignals& sensed) {
    if (result_.status == LandingStatus::numerical_failure) return false;
    const double t = time_s();
    if (t < plant_.run.hold_speed_time_s) y_[kGroundSpeed] = plant_.run.touchdown_speed_mps;

    metrics_.sample_state(t, y_, held_.modifiers.pump_drive_intact);
    const bool stopped = y_[kGroundSpeed] <= plant_.run.stop_speed_mps;
    const bool overrun = plant_.run.max_distance_m > 0 && y_[kDistance] > plant_.run.max_distance_m;
    if (stopped || overrun || t >= plant_.run.max_time_s) {
        result_.stopped = stopped;
        result_.status = stopped ? LandingStatus::ok : overrun ? LandingStatus::overrun : LandingStatus::not_stopped;
        if (observer_) observer_->on_tick({t, y_, held_, command_});
        return false;
    }
    sensed_ = hooks_ ? hooks_->sense(tick_, t, y_) : SensedSignals{y_[kGroundSpeed], y_[kWheelSpeed]};
    sensed = sensed_;
    return true;
}

void LandingLane::command(const ControllerCommand& command) {
    // Faults and backup sources act on the command → the inputs held for the next period.
    const double t = time_s();
    command_ = command;
    PlantModifiers modifiers = held_.modifiers;
    if (hooks_) hooks_->modify(tick_, t, y_, sensed_, command_, modifiers);
    inputs_switched_ = command_.braking != held_.shutoff_open || !(modifiers == held_.modifiers);
    held_.pressure_command_pa = command_.pressure_command_pa;
    held_.shutoff_open = command_.braking;
    held_.modifiers = modifiers;
    metrics_.sample_command(t, y_, command_, held_.modifiers.pump_drive_intact);
    if (observer_) observer_->on_tick({t, y_, held_, command_});
}

void LandingLane::end_period(bool integrated) {
    if (!integrated) result_.status = LandingStatus::numerical_failure;
    ++tick_;
}

LandingResult LandingLane::finish(const IntegratorStats& integrator) {
    result_.integrator = integrator;
    metrics_.finish(result_);
    return result_;
}

}  // namespace isbs
