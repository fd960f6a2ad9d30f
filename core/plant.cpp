#include "plant.h"


namespace isbs {

PlantOf<double> plant_of(const Parameters& p) {
    return {p.env,   p.aircraft, p.wheel, p.runway,      p.brake, p.pump,     p.relief,
            p.supply, p.fluid,   p.accumulator, p.servo, p.actuator, p.motors};
}

PlantInputsOf<double> inputs_of(const PlantInputs& u) {
    const PlantModifiers& m = u.modifiers;
    const auto flag = [](bool on) { return on ? 1.0 : 0.0; };
    return {u.pressure_command_pa, flag(u.shutoff_open), flag(m.pump_drive_intact), m.pilot_leak_factor,
            m.extra_supply_leak_m3pspa, flag(m.servo_supply_blocked), flag(m.motor_on), m.motor,
            flag(m.central_connected), m.central};
}

State plant_rates(const Parameters& p, const State& y, const PlantInputs& u, PlantOutputs& out) {
    return to_state(plant_rates(plant_of(p), to_array(y), inputs_of(u), out));
}

State initial_state(const Parameters& p) {
    State y;
    y[kDistance] = 0.0;
    y[kGroundSpeed] = p.run.touchdown_speed_mps;
    y[kWheelSpeed] = 0.0;
    y[kSupplyPressure] = p.supply.initial_pressure_pa;
    y[kBrakePressure] = 0.0;
    y[kSpoolPosition] = 0.0;
    y[kSwashFraction] = 1.0;
    return y;
}

State state_scales(const Parameters& p) {
    const double v0 = p.run.touchdown_speed_mps;
    State scale;
    scale[kDistance] = v0 * 1.0;  // one second of roll
    scale[kGroundSpeed] = v0;
    scale[kWheelSpeed] = v0 / p.wheel.radius_m;
    scale[kSupplyPressure] = p.pump.set_pressure_pa;
    scale[kBrakePressure] = p.pump.set_pressure_pa;
    scale[kSpoolPosition] = 1.0;
    scale[kSwashFraction] = 1.0;
    return scale;
}

}  // namespace isbs
