#pragma once
// Landings with faults, runway conditions and backup sources as a queue for
// run_landings (batch_landing.h), to compare lane widths and count allocations.

#include <bit>
#include <deque>
#include <string>
#include <vector>

#include "batch_landing.h"
#include "fault_spec.h"
#include "run.h"
#include "scenario.h"

namespace isbs::test {

/// Varied runs of paper-sim: masses, touchdown speeds and runways differ from run to
/// run, and most carry faults (sensor, pump, servo, latent) in one of the configurations.
inline std::vector<RunSpec> varied_runs(int count) {
    const Parameters p = load_scenario("paper-sim").parameters;
    const char* runways[] = {"", "dry", "wet", "snow", "icy"};
    const char* configurations[] = {"isbs", "isbs+aux-motor", "isbs+backup-motor", "isbs+central"};
    const std::vector<std::vector<const char*>> fault_sets = {
        {},
        {"pump-shaft-shear@8"},
        {"servo-leakage:k=3@2", "accumulator-precharge-loss:f=0.5"},
        {"wheel-speed-sensor:mode=stuck@20", "ground-speed-sensor:mode=bias,value=1@5"},
        {"pump-shaft-shear@4", "central-hydraulic-loss@30"},
        {"pump-wear:d=0.4"},
    };
    std::vector<RunSpec> runs;
    for (int i = 0; i < count; ++i) {
        RunSpec spec;
        spec.plant = p;
        spec.plant.aircraft.mass_kg *= 0.8 + 0.03 * (i % 13);
        spec.plant.run.touchdown_speed_mps *= 0.9 + 0.02 * (i % 7);
        spec.plant.run.max_time_s = 80;
        spec.runway = runways[i % 5];
        spec.configuration = require_configuration(configurations[(i / 2) % 4], "--config");
        for (const char* fault : fault_sets[static_cast<std::size_t>(i) % fault_sets.size()])
            spec.faults.push_back(parse_fault_spec(fault));
        runs.push_back(spec);
    }
    return runs;
}

/// Feeds `runs` to the lanes in order, `laps` times over, and keeps each run's (last)
/// result at its index.
class RunQueue : public LandingQueue {
public:
    RunQueue(const std::vector<RunSpec>& runs, double period_s)
        : runs_(runs), period_s_(period_s), results(runs.size()), monitor_trips(runs.size()) {}

    bool next(int lane, QueuedLanding& landing) override {
        if (next_ == laps * runs_.size()) return false;
        Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        slot.index = next_++ % runs_.size();
        slot.run.start(runs_[slot.index], runs_[slot.index].configuration, period_s_);
        landing = {&slot.run.plant(), slot.run.hooks(), &slot.workspace, nullptr};
        return true;
    }
    void finished(int lane, const LandingResult& result) override {
        Lane& slot = lanes_[static_cast<std::size_t>(lane)];
        results[slot.index] = result;
        monitor_trips[slot.index] = slot.run.monitor_trip_time_s();
    }
    void rewind() { next_ = 0; }
    std::size_t laps = 1;

private:
    struct Lane {
        RunLanding run;
        LandingWorkspace workspace;
        std::size_t index = 0;
    };
    const std::vector<RunSpec>& runs_;
    double period_s_;
    std::size_t next_ = 0;
    std::deque<Lane> lanes_ = std::deque<Lane>(8);

public:
    std::vector<LandingResult> results;
    std::vector<std::optional<double>> monitor_trips;
};

}  // namespace isbs::test
