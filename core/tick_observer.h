#pragma once
// A hook the landing loop calls at every controller tick (traces, energy audits).

#include "controller.h"
#include "plant.h"

namespace isbs {

struct TickSample {
    double time_s;
    const State& state;
    const PlantOutputs& outputs;        ///< evaluated with the inputs held from this tick on
    const ControllerCommand& command;   ///< this tick's command (all zero at the final tick)
};

class TickObserver {
public:
    virtual ~TickObserver() = default;
    virtual void on_tick(const TickSample& sample) = 0;
};

}  // namespace isbs
