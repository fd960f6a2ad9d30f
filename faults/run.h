#pragma once
// One landing of a campaign or of `isbs simulate`: the scenario the controller
// believes, the plant it actually meets (sampled inputs, runway condition, latent
// faults), the faults with their onsets, and the redundancy configuration.

#include <optional>
#include <string>
#include <vector>

#include "configurations.h"
#include "fault_injector.h"
#include "fault_spec.h"
#include "landing.h"

namespace isbs {

struct RunSpec {
    Parameters plant;                     ///< the scenario with any sampled inputs (before runway and faults)
    std::string runway;                   ///< runway condition; empty: the scenario's own coefficients
    std::vector<FaultSpec> faults;
    Configuration configuration = Configuration::isbs;
};

struct RunOutcome {
    LandingResult landing;
    std::optional<double> monitor_trip_time_s;
};

/// The true plant of a run: the runway condition's coefficients, the peak friction
/// scaled by runway.friction_factor (D ← D f), and the latent faults' plant edits
/// (FaultEffect::edit_plant), applied to `spec.plant`.
Parameters prepare_plant(const RunSpec& spec);

/// One run's true plant and fault injector in reusable storage (simulate_run's, or a
/// lane's of a batch, batch_landing.h): setting up a run allocates nothing.
class RunLanding {
public:
    RunLanding() = default;
    RunLanding(const RunLanding&) = delete;  // the injector refers to plant_
    RunLanding& operator=(const RunLanding&) = delete;

    /// Sets up `spec` in `configuration`; `spec.faults` must outlive the landing.
    void start(const RunSpec& spec, Configuration configuration, double period_s);
    const Parameters& plant() const { return plant_; }
    LandingHooks* hooks() { return &*injector_; }
    std::optional<double> monitor_trip_time_s() const { return injector_->monitor_trip_time_s(); }

private:
    Parameters plant_{};
    FaultInjector::Storage active_faults_{};
    std::optional<FaultInjector> injector_;
};

/// Simulates the run; `design` holds the controller's nominal model.
RunOutcome simulate_run(const RunSpec& spec, const ControllerDesign& design, const IntegratorSettings& settings,
                        LandingWorkspace& workspace, TickObserver* observer = nullptr);

}  // namespace isbs
