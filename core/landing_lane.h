#pragma once
// One landing's tick logic — sensors, faults and backup sources, metrics,
// observers — around a controller and an integrator that run it one controller
// period at a time: alone (simulate_landing) or in one lane of a batch
// (batch_landing.h), where the controller and the integrator work on all lanes at
// once. The lane owns the landing's time. Each tick: sense() → the controller →
// command() → the integrator fills the period → end_period().

#include "controller.h"
#include "landing.h"
#include "landing_metrics.h"
#include "plant.h"

namespace isbs {

class LandingLane {
public:
    /// As simulate_landing: `plant` is the true system, the design's nominal model what
    /// the controller believes. All references must outlive the lane.
    LandingLane(const Parameters& plant, const ControllerDesign& design, LandingWorkspace& workspace,
                TickObserver* observer, LandingHooks* hooks);
    LandingLane(const LandingLane&) = delete;
    LandingLane& operator=(const LandingLane&) = delete;

    /// Samples this tick's state and what the sensors read of it; false when the landing
    /// ends at this tick (stopped, overran, out of time, or the last period failed).
    bool sense(SensedSignals& sensed);
    /// This tick's time [s].
    double time_s() const { return static_cast<double>(tick_) * period_s_; }
    /// The controller's command at this tick: sets the inputs held over the next period.
    void command(const ControllerCommand& command);
    /// After the integrator has filled the period (or failed: the landing ends, and the
    /// next begin_period says so).
    void end_period(bool integrated);

    /// The true state, advanced by the integrator between begin_period and end_period.
    State& state() { return y_; }
    const PlantInputs& held() const { return held_; }
    /// A held input switched at this tick: the integrator's Jacobian is stale.
    bool inputs_switched() const { return inputs_switched_; }
    double period_s() const { return period_s_; }

    /// The landing's result once it has ended, with the integrator's stats.
    LandingResult finish(const IntegratorStats& integrator);

private:
    const Parameters& plant_;
    double period_s_;
    TickObserver* observer_;
    LandingHooks* hooks_;
    LandingMetrics metrics_;
    State y_;
    PlantInputs held_;
    ControllerCommand command_;
    long tick_ = 0;
    SensedSignals sensed_{};
    bool inputs_switched_ = false;
    LandingResult result_;
};

}  // namespace isbs
