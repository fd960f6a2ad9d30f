#include "run.h"

#include "runway_conditions.h"

namespace isbs {

Parameters prepare_plant(const RunSpec& spec) {
    Parameters plant = spec.plant;
    if (!spec.runway.empty()) plant.runway = require_runway_condition(spec.runway, "runway").coefficients;
    plant.runway.D *= plant.run.runway_friction_factor;
    for (const FaultSpec& fault : spec.faults)
        if (const auto edit = fault.info().effect.edit_plant) edit(plant, fault);
    return plant;
}

void RunLanding::start(const RunSpec& spec, Configuration configuration, double period_s) {
    injector_.reset();
    plant_ = prepare_plant(spec);
    injector_.emplace(plant_, configuration, spec.faults, period_s, active_faults_);
}

RunOutcome simulate_run(const RunSpec& spec, const ControllerDesign& design, const IntegratorSettings& settings,
                        LandingWorkspace& workspace, TickObserver* observer) {
    RunLanding run;
    run.start(spec, spec.configuration, design.nominal.controller.period_s);
    RunOutcome outcome;
    outcome.landing = simulate_landing(run.plant(), design, settings, workspace, observer, run.hooks());
    outcome.monitor_trip_time_s = run.monitor_trip_time_s();
    return outcome;
}

}  // namespace isbs
