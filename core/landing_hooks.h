#pragma once
// The seam through which faults and backup sources enter a landing: what the
// sensors read, and what the plant is changed by, each controller tick. core calls
// these and knows nothing of what implements them.

#include "controller.h"
#include "plant_modifiers.h"
#include "state.h"

namespace isbs {

/// What the controller (and anything else on the aircraft) reads of the true state.
struct SensedSignals {
    double ground_speed_mps;   ///< v_m (nose-wheel sensor)
    double wheel_speed_radps;  ///< ω_m
};

class LandingHooks {
public:
    virtual ~LandingHooks() = default;
    /// The sensed signals at tick `tick` (time t) from the true state.
    virtual SensedSignals sense(long tick, double time_s, const State& y) = 0;
    /// Updates the plant modifiers for the period that starts at this tick, once the
    /// controller has decided `command` from `sensed`.
    virtual void modify(long tick, double time_s, const State& y, const SensedSignals& sensed,
                        const ControllerCommand& command, PlantModifiers& modifiers) = 0;
};

}  // namespace isbs
