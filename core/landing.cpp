#include "landing.h"

#include "landing_lane.h"

namespace isbs {

std::string_view status_name(LandingStatus status) {
    switch (status) {
        case LandingStatus::ok: return "ok";
        case LandingStatus::not_stopped: return "not-stopped";
        case LandingStatus::numerical_failure: return "numerical-failure";
        case LandingStatus::overrun: return "overrun";
    }
    return "unknown";
}

IntegratorSettings integrator_settings(const Parameters& p, const RosenbrockTableau& method) {
    IntegratorSettings settings;
    settings.method = &method;
    settings.rtol = p.solver.rtol;
    settings.atol_fraction = p.solver.atol_fraction;
    settings.jacobian_max_age = static_cast<int>(p.solver.jacobian_max_age);
    return settings;
}

IntegratorSettings reference_integrator_settings() {
    IntegratorSettings settings;
    settings.method = &kRos3p;
    settings.rtol = 1e-9;
    settings.atol_fraction = 1e-9;
    settings.jacobian_max_age = 1;
    return settings;
}

LandingResult simulate_landing(const Parameters& plant, const ControllerDesign& design,
                               const IntegratorSettings& settings, LandingWorkspace& workspace,
                               TickObserver* observer, LandingHooks* hooks) {
    LandingLane lane(plant, design, workspace, observer, hooks);
    AntiSkidController controller(design);
    Rosenbrock<double> integrator(settings, to_array(state_scales(plant)));
    const PlantOf<double> coefficients = plant_of(plant);
    PlantInputsOf<double> inputs;
    SensedSignals sensed;
    while (lane.sense(sensed)) {
        lane.command(controller.update(lane.time_s(), sensed.ground_speed_mps, sensed.wheel_speed_radps));
        if (lane.inputs_switched()) integrator.invalidate_jacobian(true);
        inputs = inputs_of(lane.held());
        StateOf<double> y = to_array(lane.state());
        const bool integrated = integrator.advance(PlantProblem<double>{coefficients, inputs}, y, lane.period_s());
        lane.state() = to_state(y);
        lane.end_period(integrated);
    }
    return lane.finish(integrator.stats());
}

LandingResult simulate_landing(const Parameters& scenario, TickObserver* observer) {
    LandingWorkspace workspace;
    return simulate_landing(scenario, design_controller(scenario), integrator_settings(scenario), workspace, observer);
}

}  // namespace isbs
