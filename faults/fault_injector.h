#pragma once
// The one injection point of faults and backup sources into a landing: a
// LandingHooks that corrupts the sensed signals and sets the plant modifiers each
// tick from the run's faults (each from its onset) and configuration.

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
    /// `plant` supplies the monitor's and backup sources' parameters; `period_s` is the
    /// tick. `faults` must outlive the injector. Allocates nothing (a run allocates
    /// nothing once its workspace is set up); InputError beyond kMaxRunFaults faults.
    FaultInjector(const Parameters& plant, Configuration configuration, std::span<const FaultSpec> faults,
                  double period_s);
    FaultInjector(const FaultInjector&) = delete;  // faults_ views its own storage_
    FaultInjector& operator=(const FaultInjector&) = delete;

    SensedSignals sense(long tick, double time_s, const State& y) override;
    void modify(long tick, double time_s, const State& y, const SensedSignals& sensed,
                const ControllerCommand& command, PlantModifiers& modifiers) override;

    std::optional<double> monitor_trip_time_s() const { return monitor_.trip_time_s(); }

private:
    struct ActiveFault {
        const FaultSpec* spec;
        long onset_tick;              ///< the first tick at or after the onset
        double stuck_reading = 0.0;   ///< a stuck sensor's held value
    };

    bool active(const ActiveFault& fault, long tick) const { return tick >= fault.onset_tick; }
    bool any_active(FaultKind kind, long tick) const;
    /// A sensor fault's reading from the (possibly already corrupted) `reading`.
    double corrupt(ActiveFault& fault, long tick, double reading) const;

    const Parameters& plant_;
    Configuration configuration_;
    std::array<ActiveFault, kMaxRunFaults> storage_{};
    std::span<ActiveFault> faults_;   ///< the run's faults, in storage_
    SupplyMonitor monitor_;
};

}  // namespace isbs
