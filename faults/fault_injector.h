#pragma once
// The one injection point of faults and backup sources into a landing: a
// LandingHooks that sets the plant modifiers each tick from the configuration's
// backup source and then applies the catalogue effects (fault_catalogue.h) of the
// run's faults, each from its onset, and corrupts the sensed signals likewise. A
// fault inert in the configuration (fault_acts_in) is not applied at all.

#include <array>
#include <optional>
#include <span>

#include "configurations.h"
#include "fault_spec.h"
#include "landing_hooks.h"
#include "parameters.h"
#include "supply_monitor.h"

namespace isbs {

/// The most faults one landing carries (a campaign's limit too).
inline constexpr std::size_t kMaxRunFaults = 64;

class FaultInjector : public LandingHooks {
public:
    /// A fault of the run, as the injector tracks it.
    struct ActiveFault {
        const FaultSpec* spec;
        long onset_tick;              ///< the first tick at or after the onset
        double held_reading = 0.0;    ///< a sensor's last reading before the onset
    };
    /// Storage for the faults of one run, owned by whoever runs it (run.h's RunLanding).
    using Storage = std::array<ActiveFault, kMaxRunFaults>;

    /// `plant` supplies the monitor's and backup sources' parameters; `period_s` is the
    /// tick. `faults` and `storage` must outlive the injector. Allocates nothing (a run
    /// allocates nothing once its workspace is set up); InputError beyond kMaxRunFaults faults.
    FaultInjector(const Parameters& plant, Configuration configuration, std::span<const FaultSpec> faults,
                  double period_s, Storage& storage);
    FaultInjector(const FaultInjector&) = delete;
    FaultInjector& operator=(const FaultInjector&) = delete;

    SensedSignals sense(long tick, double time_s, const State& y) override;
    void modify(long tick, double time_s, const State& y, const SensedSignals& sensed,
                const ControllerCommand& command, PlantModifiers& modifiers) override;

    std::optional<double> monitor_trip_time_s() const { return monitor_.trip_time_s(); }

private:
    bool active(const ActiveFault& fault, long tick) const { return tick >= fault.onset_tick; }
    /// A sensor fault's reading from the (possibly already corrupted) `reading`.
    double corrupt(ActiveFault& fault, long tick, double reading) const;
    /// The configuration's backup source this tick: a motor or the central line.
    void set_backup_source(double time_s, const State& y, const SensedSignals& sensed, const ControllerCommand& command,
                           PlantModifiers& modifiers);

    const Parameters& plant_;
    Configuration configuration_;
    std::span<ActiveFault> faults_;   ///< the run's faults that act in the configuration, in the storage
    SupplyMonitor monitor_;
};

}  // namespace isbs
