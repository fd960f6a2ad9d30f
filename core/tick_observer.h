#pragma once
// A hook the landing loop calls at every controller tick (traces, energy audits).

#include "controller.h"
#include "plant.h"

namespace isbs {

/// The state at a tick and what the plant is given from it on. Observers that
/// need forces or flows evaluate plant_outputs(plant, state, inputs) themselves.
struct TickSample {
    double time_s;
    const State& state;
    const PlantInputs& inputs;          ///< held from this tick on (the last ones at the final tick)
    const ControllerCommand& command;   ///< this tick's command (the previous one at the final tick)
};

class TickObserver {
public:
    virtual ~TickObserver() = default;
    virtual void on_tick(const TickSample& sample) = 0;
};

}  // namespace isbs
