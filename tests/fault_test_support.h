#pragma once
// Shared set-up of the fault tests: one paper-sim landing with faults, a runway
// condition and a configuration, as `isbs simulate` would run it.

#include <initializer_list>
#include <string>
#include <vector>

#include "run.h"
#include "scenario.h"

namespace isbs::test {

/// Records the state at every tick.
class StateRecorder : public TickObserver {
public:
    void on_tick(const TickSample& sample) override { states.push_back(sample.state); }
    std::vector<State> states;
};

inline RunOutcome run_paper_sim(std::initializer_list<const char*> faults, const std::string& configuration = "isbs",
                                const std::string& runway = "", double t_max_s = 600,
                                TickObserver* observer = nullptr) {
    Parameters p = load_scenario("paper-sim").parameters;
    p.run.max_time_s = t_max_s;
    RunSpec spec;
    spec.plant = p;
    spec.runway = runway;
    spec.configuration = require_configuration(configuration, "--config");
    for (const char* fault : faults) spec.faults.push_back(parse_fault_spec(fault));
    LandingWorkspace workspace;
    return simulate_run(spec, design_controller(p), integrator_settings(p), workspace, observer);
}

}  // namespace isbs::test
