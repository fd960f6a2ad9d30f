#include "fault_injector.h"

#include <cmath>

#include "input_error.h"

namespace isbs {

FaultInjector::FaultInjector(const Parameters& plant, Configuration configuration, std::span<const FaultSpec> faults,
                             double period_s)
    : plant_(plant), configuration_(configuration), monitor_(plant.monitor) {
    if (faults.size() > kMaxRunFaults)
        throw InputError({"", 0, "--fault"}, "at most " + std::to_string(kMaxRunFaults) + " faults in one landing");
    for (std::size_t i = 0; i < faults.size(); ++i) {
        // A fault acts from the first controller tick at or after its onset.
        const auto onset_tick = static_cast<long>(std::ceil(faults[i].onset_s / period_s - 1e-9));
        storage_[i] = {&faults[i], onset_tick < 0 ? 0 : onset_tick};
    }
    faults_ = std::span(storage_).first(faults.size());
}

bool FaultInjector::any_active(FaultKind kind, long tick) const {
    for (const ActiveFault& fault : faults_)
        if (fault.spec->kind == kind && active(fault, tick)) return true;
    return false;
}

double FaultInjector::corrupt(ActiveFault& fault, long tick, double reading) const {
    if (!active(fault, tick)) {
        fault.stuck_reading = reading;  // the last value read before the onset
        return reading;
    }
    if (tick == 0) fault.stuck_reading = reading;
    switch (fault.spec->info().modes[static_cast<std::size_t>(fault.spec->mode)].mode) {
        case SensorMode::bias: return reading + fault.spec->mode_value;
        case SensorMode::scale: return reading * (1.0 + fault.spec->mode_value);
        case SensorMode::stuck: return fault.stuck_reading;
        case SensorMode::dropout: return 0.0;
    }
    return reading;  // unreachable: every mode is handled above (-Wswitch names a new one)
}

SensedSignals FaultInjector::sense(long tick, double, const State& y) {
    SensedSignals sensed{y[kGroundSpeed], y[kWheelSpeed]};
    for (ActiveFault& fault : faults_) {
        if (fault.spec->kind == FaultKind::ground_speed_sensor)
            sensed.ground_speed_mps = corrupt(fault, tick, sensed.ground_speed_mps);
        else if (fault.spec->kind == FaultKind::wheel_speed_sensor)
            sensed.wheel_speed_radps = corrupt(fault, tick, sensed.wheel_speed_radps);
    }
    return sensed;
}

void FaultInjector::modify(long tick, double time_s, const State& y, const SensedSignals& sensed,
                           const ControllerCommand& command, PlantModifiers& modifiers) {
    modifiers = PlantModifiers{};

    // Faults of the plant itself.
    for (const ActiveFault& fault : faults_) {
        if (!active(fault, tick)) continue;
        switch (fault.spec->kind) {
            case FaultKind::pump_shaft_shear: modifiers.pump_drive_intact = false; break;
            case FaultKind::servo_leakage: modifiers.pilot_leak_factor *= fault.spec->severity[0]; break;
            case FaultKind::relief_stuck_open: modifiers.extra_supply_leak_m3pspa += fault.spec->severity[0]; break;
            case FaultKind::shutoff_stuck_closed: modifiers.servo_supply_blocked = true; break;
            case FaultKind::pump_wear:
            case FaultKind::accumulator_precharge_loss: break;  // latent: on the plant's parameters (run.cpp)
            case FaultKind::wheel_speed_sensor:
            case FaultKind::ground_speed_sensor: break;         // on the readings (sense)
            case FaultKind::central_hydraulic_loss:
            case FaultKind::backup_motor_fail: break;           // on the backup source, below
        }
    }

    // The configuration's backup source.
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
            if (engaged_after(plant_.backup_motor.engage_time_s) && !any_active(FaultKind::backup_motor_fail, tick))
                drive(plant_.backup_motor.motor);
            break;
        case Configuration::central:
            if (engaged_after(plant_.central.switch_time_s)) {
                modifiers.central_connected = true;
                const bool lost = any_active(FaultKind::central_hydraulic_loss, tick);
                modifiers.central = {lost ? 0.0 : plant_.central.supply_pressure_pa, plant_.central.line_gain_m3pssqrtpa};
            }
            break;
    }
}

}  // namespace isbs
