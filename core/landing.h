#pragma once
// One landing roll: the tick loop that owns time. Each controller period it samples
// the sensors, lets the controller decide, and integrates the plant with the
// command held (zero-order hold), until the stop, the give-up time or a failure.

#include <vector>

#include "landing_result.h"
#include "parameters.h"
#include "controller.h"
#include "landing_hooks.h"
#include "rosenbrock.h"
#include "tick_observer.h"

namespace isbs {

/// Reusable storage of one thread's landings: after the first landing of a given
/// length nothing more is allocated.
struct LandingWorkspace {
    std::vector<double> brake_pressure_samples;
};

/// Integrator settings from the `solver.*` parameters, with the given method.
IntegratorSettings integrator_settings(const Parameters& p, const RosenbrockTableau& method = kRos2);

/// The tight-tolerance reference mode for accuracy checks: ROS3P, exact-Jacobian
/// refresh every step, rtol 1e-9.
IntegratorSettings reference_integrator_settings();

/// Simulates one landing. `plant` is the true system; the design's nominal model is
/// what the controller believes (and the source of the tick period and the metric
/// definitions). `hooks` (faults, backup sources) may corrupt the sensed signals and
/// modify the plant each tick; without them the sensors are perfect and the plant
/// healthy. Allocates nothing once the workspace has grown.
LandingResult simulate_landing(const Parameters& plant, const ControllerDesign& design,
                               const IntegratorSettings& settings, LandingWorkspace& workspace,
                               TickObserver* observer = nullptr, LandingHooks* hooks = nullptr);

/// One landing of an unperturbed scenario (plant = nominal), default settings.
LandingResult simulate_landing(const Parameters& scenario, TickObserver* observer = nullptr);

}  // namespace isbs
