#include "fault_injector.h"

#include <cmath>

#include "input_error.h"

namespace isbs {

FaultInjector::FaultInjector(const Parameters& plant, Configuration configuration, std::span<const FaultSpec> faults,
                             double period_s, Storage& storage)
    : plant_(plant), configuration_(configuration), monitor_(plant.monitor) {
    if (faults.size() > kMaxRunFaults)
        throw InputError({"", 0, "--fault"}, "at most " + std::to_string(kMaxRunFaults) + " faults in one landing");
    std::size_t acting = 0;
    for (const FaultSpec& fault : faults) {
        if (!fault_acts_in(fault.kind, configuration)) continue;
        // A fault acts from the first controller tick at or after its onset.
        const auto onset_tick = static_cast<long>(std::ceil(fault.onset_s / period_s - 1e-9));
        storage[acting++] = {&fault, onset_tick < 0 ? 0 : onset_tick};
    }
    faults_ = std::span(storage).first(acting);
}

double FaultInjector::corrupt(ActiveFault& fault, long tick, double reading) const {
    if (!active(fault, tick)) {
        fault.held_reading = reading;  // the last value read before the onset
        return reading;
    }
    if (tick == 0) fault.held_reading = reading;
    const FaultSpec& spec = *fault.spec;
    return spec.info().modes[static_cast<std::size_t>(spec.mode)].transform(reading, spec.mode_value,
                                                                            fault.held_reading);
}

SensedSignals FaultInjector::sense(long tick, double, const State& y) {
    SensedSignals sensed{y[kGroundSpeed], y[kWheelSpeed]};
    for (ActiveFault& fault : faults_)
        if (const auto reading = fault.spec->info().effect.reading)
            sensed.*reading = corrupt(fault, tick, sensed.*reading);
    return sensed;
}

void FaultInjector::modify(long tick, double time_s, const State& y, const SensedSignals& sensed,
                           const ControllerCommand& command, PlantModifiers& modifiers) {
    modifiers = PlantModifiers{};
    set_backup_source(time_s, y, sensed, command, modifiers);
    for (const ActiveFault& fault : faults_)
        if (const auto edit = fault.spec->info().effect.edit_modifiers; edit && active(fault, tick))
            edit(modifiers, *fault.spec);
}

void FaultInjector::set_backup_source(double time_s, const State& y, const SensedSignals& sensed,
                                      const ControllerCommand& command, PlantModifiers& modifiers) {
    monitor_.update(time_s, y[kSupplyPressure], sensed.ground_speed_mps, command.braking);
    const std::optional<double> trip_s = monitor_.trip_time_s();
    const auto engaged_after = [&](double delay_s) { return trip_s && time_s >= *trip_s + delay_s - 1e-9; };
    const auto drive = [&](const MotorParameters& motor) {
        modifiers.motor_on = true;
        modifiers.motor = {motor.power_max_w, motor.flow_max_m3ps, motor.efficiency};
    };
    switch (configuration_) {
        case Configuration::isbs: break;
        case Configuration::aux_motor:
            if (command.braking && sensed.ground_speed_mps < plant_.aux_motor.on_speed_mps) drive(plant_.aux_motor.motor);
            break;
        case Configuration::backup_motor:
            if (engaged_after(plant_.backup_motor.engage_time_s)) drive(plant_.backup_motor.motor);
            break;
        case Configuration::central:
            if (engaged_after(plant_.central.switch_time_s)) {
                modifiers.central_connected = true;
                modifiers.central = {plant_.central.supply_pressure_pa, plant_.central.line_gain_m3pssqrtpa};
            }
            break;
    }
}

}  // namespace isbs
