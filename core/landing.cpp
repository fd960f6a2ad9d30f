#include "landing.h"

#include <cmath>

#include "controller.h"
#include "landing_metrics.h"
#include "plant.h"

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
    const Parameters& nominal = design.nominal;
    const double period_s = nominal.controller.period_s;
    const auto max_ticks = static_cast<std::size_t>(std::ceil(plant.run.max_time_s / period_s)) + 2;
    if (workspace.brake_pressure_samples.capacity() < max_ticks) workspace.brake_pressure_samples.reserve(max_ticks);

    AntiSkidController controller(design);
    RosenbrockIntegrator integrator(settings, state_scales(plant));
    LandingMetrics metrics(plant, nominal.metrics, period_s, workspace.brake_pressure_samples);
    LandingResult result;

    State y = initial_state(plant);
    PlantInputs held;
    ControllerCommand command;
    const auto rates = [&](const State& state) { return derivatives(plant, state, held); };

    for (long tick = 0;; ++tick) {
        const double t = static_cast<double>(tick) * period_s;
        if (t < plant.run.hold_speed_time_s) y[kGroundSpeed] = plant.run.touchdown_speed_mps;

        metrics.sample_state(t, y);
        const bool stopped = y[kGroundSpeed] <= plant.run.stop_speed_mps;
        const bool overrun = plant.run.max_distance_m > 0 && y[kDistance] > plant.run.max_distance_m;
        if (stopped || overrun || t >= plant.run.max_time_s) {
            result.stopped = stopped;
            result.status = stopped ? LandingStatus::ok : overrun ? LandingStatus::overrun : LandingStatus::not_stopped;
            if (observer) observer->on_tick({t, y, held, command});
            break;
        }

        // Sensors → controller → faults and backup sources → held inputs for the next period.
        const SensedSignals sensed =
            hooks ? hooks->sense(tick, t, y) : SensedSignals{y[kGroundSpeed], y[kWheelSpeed]};
        command = controller.update(t, sensed.ground_speed_mps, sensed.wheel_speed_radps);
        PlantModifiers modifiers = held.modifiers;
        if (hooks) hooks->modify(tick, t, y, sensed, command, modifiers);
        if (command.braking != held.shutoff_open || !(modifiers == held.modifiers)) integrator.invalidate_jacobian();
        held.pressure_command_pa = command.pressure_command_pa;
        held.shutoff_open = command.braking;
        held.modifiers = modifiers;
        metrics.sample_command(t, y, command);
        if (observer) observer->on_tick({t, y, held, command});

        if (!integrator.advance(rates, y, period_s)) {
            result.status = LandingStatus::numerical_failure;
            break;
        }
    }
    result.integrator = integrator.stats();
    metrics.finish(result);
    return result;
}

LandingResult simulate_landing(const Parameters& scenario, TickObserver* observer) {
    LandingWorkspace workspace;
    return simulate_landing(scenario, design_controller(scenario), integrator_settings(scenario), workspace, observer);
}

}  // namespace isbs
