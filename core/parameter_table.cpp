#include "parameter_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "atomic_file.h"
#include "text.h"

namespace isbs {
namespace {

#define ISBS_FIELD(path) [](Parameters& p) -> double& { return p.path; }

// clang-format off
const std::array kTable = {
    // key, unit, default, min, max, doc, field
    ParameterInfo{"env.g", "m/s^2", 9.81, 0.1, 100, "gravity", ISBS_FIELD(env.gravity_mps2)},
    ParameterInfo{"env.rho", "kg/m^3", 1.225, 0, 10, "air density", ISBS_FIELD(env.air_density_kgpm3)},

    ParameterInfo{"aircraft.mass", "kg", 5600, 1, 1e6, "aircraft mass carried by the braked wheel", ISBS_FIELD(aircraft.mass_kg)},
    ParameterInfo{"aircraft.wing_area", "m^2", 30, 0, 1e4, "wing area share of that wheel", ISBS_FIELD(aircraft.wing_area_m2)},
    ParameterInfo{"aircraft.cd", "-", 0.09, 0, 10, "ground-roll drag coefficient", ISBS_FIELD(aircraft.drag_coefficient)},
    ParameterInfo{"aircraft.cl", "-", 0.30, 0, 10, "ground-roll lift coefficient", ISBS_FIELD(aircraft.lift_coefficient)},
    ParameterInfo{"aircraft.f0", "-", 0.010, 0, 1, "rolling resistance, constant part", ISBS_FIELD(aircraft.rolling_f0)},
    ParameterInfo{"aircraft.f1", "s/m", 5e-5, 0, 0.1, "rolling resistance, speed part", ISBS_FIELD(aircraft.rolling_f1_spm)},
    ParameterInfo{"aircraft.fixed_load", "N", 0, 0, 1e8, "fixed vertical tyre load (test bench); 0: F_v = max(0, M g - F_L)", ISBS_FIELD(aircraft.fixed_load_n)},

    ParameterInfo{"wheel.radius", "m", 0.56, 0.01, 10, "rolling radius", ISBS_FIELD(wheel.radius_m)},
    ParameterInfo{"wheel.inertia", "kg*m^2", 40, 0.01, 1e5, "wheel, tyre and rotating brake parts", ISBS_FIELD(wheel.inertia_kgm2)},
    ParameterInfo{"wheel.slip_speed_floor", "m/s", 1, 0.01, 100, "slip ratio denominator floor: s = (v - w R) / max(v, floor)", ISBS_FIELD(wheel.slip_speed_floor_mps)},

    ParameterInfo{"runway.B", "-", 10, 0.1, 100, "magic-formula stiffness factor (dry)", ISBS_FIELD(runway.B)},
    ParameterInfo{"runway.C", "-", 1.9, 0.1, 10, "magic-formula shape factor (dry)", ISBS_FIELD(runway.C)},
    ParameterInfo{"runway.D", "-", 0.232, 0, 2, "magic-formula peak friction coefficient (dry)", ISBS_FIELD(runway.D)},
    ParameterInfo{"runway.E", "-", 0.97, -10, 1, "magic-formula curvature factor (dry)", ISBS_FIELD(runway.E)},
    ParameterInfo{"runway.friction_factor", "-", 1, 0.1, 2,
                  "scales the true runway's peak friction D, also a runway condition's (the controller keeps the nominal D)",
                  ISBS_FIELD(run.runway_friction_factor)},

    ParameterInfo{"brake.torque_gain", "N*m/Pa", 1.1e-3, 1e-9, 1, "k_T = f_c R_b A_b N_f, lumped", ISBS_FIELD(brake.torque_gain_nmpa)},
    ParameterInfo{"brake.p_return", "Pa", 0.3e6, 0, 1e8, "return-spring pressure", ISBS_FIELD(brake.return_pressure_pa)},
    ParameterInfo{"brake.omega_eps", "rad/s", 0.2, 1e-6, 100, "friction regularisation speed", ISBS_FIELD(brake.omega_eps_radps)},

    ParameterInfo{"pump.displacement", "m^3/rev", 0.85e-6, 0, 1e-3, "full-stroke displacement", ISBS_FIELD(pump.displacement_m3prev)},
    ParameterInfo{"pump.gear_ratio", "-", 4.7, 0, 100, "pump speed / wheel speed", ISBS_FIELD(pump.gear_ratio)},
    ParameterInfo{"pump.eta_v", "-", 0.92, 0, 1, "volumetric efficiency", ISBS_FIELD(pump.eta_volumetric)},
    ParameterInfo{"pump.eta_m", "-", 0.90, 0.01, 1, "mechanical efficiency", ISBS_FIELD(pump.eta_mechanical)},
    ParameterInfo{"pump.p_set", "Pa", 21e6, 1e5, 1e9, "compensator set pressure", ISBS_FIELD(pump.set_pressure_pa)},
    ParameterInfo{"pump.dp_reg", "Pa", 0.6e6, 1e3, 1e8, "compensator regulation band", ISBS_FIELD(pump.regulation_band_pa)},
    ParameterInfo{"pump.tau_swash", "s", 0.03, 1e-5, 10, "swash-plate time constant", ISBS_FIELD(pump.swash_time_constant_s)},

    ParameterInfo{"relief.p_crack", "Pa", 21.3e6, 1e5, 1e9, "security-valve cracking pressure", ISBS_FIELD(relief.crack_pressure_pa)},
    ParameterInfo{"relief.gain", "m^3/(s*Pa)", 5e-10, 0, 1e-6, "security-valve flow gain", ISBS_FIELD(relief.gain_m3pspa)},

    ParameterInfo{"supply.line_volume", "m^3", 0.05e-3, 1e-9, 1, "oil volume of the supply node", ISBS_FIELD(supply.line_volume_m3)},
    ParameterInfo{"supply.p_initial", "Pa", 0.1e6, 0, 1e9, "supply pressure at touchdown", ISBS_FIELD(supply.initial_pressure_pa)},
    ParameterInfo{"fluid.bulk_modulus", "Pa", 1.2e9, 1e6, 1e11, "effective bulk modulus", ISBS_FIELD(fluid.bulk_modulus_pa)},

    ParameterInfo{"accumulator.gas_volume", "m^3", 0.027e-3, 0, 1, "gas volume at precharge", ISBS_FIELD(accumulator.gas_volume_m3)},
    ParameterInfo{"accumulator.precharge", "Pa", 5e6, 0, 1e9, "gas precharge pressure", ISBS_FIELD(accumulator.precharge_pa)},
    ParameterInfo{"accumulator.kappa", "-", 1.4, 1, 2, "polytropic exponent", ISBS_FIELD(accumulator.polytropic_exponent)},

    ParameterInfo{"servo.pilot_leak", "m^3/(s*Pa)", 3.2e-13, 0, 1e-9, "pilot-stage leakage (0.4 L/min at 21 MPa)", ISBS_FIELD(servo.pilot_leak_m3pspa)},
    ParameterInfo{"servo.flow_gain", "m^3/(s*sqrt(Pa))", 2.0e-8, 0, 1e-5, "main-stage flow gain at full opening", ISBS_FIELD(servo.flow_gain_m3pssqrtpa)},
    ParameterInfo{"servo.tau", "s", 0.004, 1e-5, 10, "spool time constant", ISBS_FIELD(servo.time_constant_s)},
    ParameterInfo{"servo.k_fb", "-", 4, 1e-3, 1e3, "pressure-feedback gain", ISBS_FIELD(servo.feedback_gain)},
    ParameterInfo{"servo.p_fbref", "Pa", 21e6, 1e3, 1e9, "pressure-feedback scale", ISBS_FIELD(servo.feedback_reference_pa)},
    ParameterInfo{"servo.dp_eps", "Pa", 1e4, 1, 1e7, "orifice-law regularisation", ISBS_FIELD(servo.orifice_eps_pa)},

    ParameterInfo{"actuator.volume", "m^3", 0.02e-3, 0, 1, "chamber oil volume", ISBS_FIELD(actuator.volume_m3)},
    ParameterInfo{"actuator.gap_volume", "m^3", 6e-6, 0, 1, "oil to take up the running clearance", ISBS_FIELD(actuator.gap_volume_m3)},
    ParameterInfo{"actuator.p_contact", "Pa", 0.8e6, 1e3, 1e8, "pressure at which the disks touch", ISBS_FIELD(actuator.contact_pressure_pa)},
    ParameterInfo{"actuator.compliance", "m^3/Pa", 2.0e-14, 0, 1e-8, "disk-stack compliance A_b^2/K_d", ISBS_FIELD(actuator.compliance_m3ppa)},
    ParameterInfo{"actuator.leak", "m^3/(s*Pa)", 0, 0, 1e-9, "chamber leakage", ISBS_FIELD(actuator.leak_m3pspa)},
    ParameterInfo{"actuator.contact_width", "Pa", 0.1e6, 1, 1e8, "width of the clearance-to-contact blend", ISBS_FIELD(actuator.contact_width_pa)},

    ParameterInfo{"controller.period", "s", 0.005, 1e-4, 0.1, "sampling period T_s", ISBS_FIELD(controller.period_s)},
    ParameterInfo{"controller.v_brake", "m/s", 75, 0, 1e3, "braking starts below this sensed ground speed", ISBS_FIELD(controller.brake_speed_mps)},
    ParameterInfo{"controller.slip_ref", "-", 0.15, 0.01, 0.9, "slip target", ISBS_FIELD(controller.slip_ref)},
    ParameterInfo{"controller.q1", "-", 1.6e5, 1e-9, 1e12, "LQR weight on the slip-error integral", ISBS_FIELD(controller.q1)},
    ParameterInfo{"controller.q2", "-", 800, 0, 1e12, "LQR weight on the slip error", ISBS_FIELD(controller.q2)},
    ParameterInfo{"controller.r", "-", 1, 1e-9, 1e12, "LQR weight on the input", ISBS_FIELD(controller.r)},
    ParameterInfo{"controller.z_limit", "s", 0.2, 0, 10, "clamp of the slip-error integral z", ISBS_FIELD(controller.integral_limit)},
    ParameterInfo{"controller.p_cmd_max", "Pa", 12e6, 0, 1e9, "pressure command limit", ISBS_FIELD(controller.pressure_command_max_pa)},
    ParameterInfo{"controller.v_antiskid_off", "m/s", 2, 0.01, 1e3, "anti-skid off below this sensed speed", ISBS_FIELD(controller.antiskid_off_speed_mps)},
    ParameterInfo{"controller.p_hold", "Pa", 6e6, 0, 1e9, "pressure command once anti-skid is off", ISBS_FIELD(controller.hold_pressure_pa)},
    ParameterInfo{"controller.brake_start_time", "s", -1, -1, 1e5, "fixed braking start time; < 0: start by v_brake", ISBS_FIELD(controller.brake_start_time_s)},

    ParameterInfo{"monitor.p_low", "Pa", 9e6, 0, 1e9, "supply-pressure monitor: trips when p_s stays below this", ISBS_FIELD(monitor.low_pressure_pa)},
    ParameterInfo{"monitor.t_detect", "s", 0.1, 0, 100, "... at every tick for this long", ISBS_FIELD(monitor.detect_time_s)},
    ParameterInfo{"monitor.t_arm", "s", 1.0, 0, 1e4, "armed this long after braking starts", ISBS_FIELD(monitor.arm_time_s)},
    ParameterInfo{"monitor.v_min", "m/s", 8.0, 0, 1e3, "armed only at sensed ground speeds from this up", ISBS_FIELD(monitor.min_speed_mps)},
    ParameterInfo{"aux_motor.v_on", "m/s", 6.0, 0, 1e3, "aux motor runs while braking below this sensed speed", ISBS_FIELD(aux_motor.on_speed_mps)},
    ParameterInfo{"aux_motor.power_max", "W", 150, 0, 1e6, "aux motor power", ISBS_FIELD(aux_motor.motor.power_max_w)},
    ParameterInfo{"aux_motor.flow_max", "m^3/s", 1.0e-5, 0, 1e-2, "aux motor pump flow limit", ISBS_FIELD(aux_motor.motor.flow_max_m3ps)},
    ParameterInfo{"aux_motor.efficiency", "-", 0.8, 0.01, 1, "aux motor-pump efficiency", ISBS_FIELD(aux_motor.motor.efficiency)},
    ParameterInfo{"backup_motor.t_engage", "s", 0.3, 0, 100, "backup motor starts this long after the monitor trips", ISBS_FIELD(backup_motor.engage_time_s)},
    ParameterInfo{"backup_motor.power_max", "W", 350, 0, 1e6, "backup motor power (about a fifth of the brake's peak)", ISBS_FIELD(backup_motor.motor.power_max_w)},
    ParameterInfo{"backup_motor.flow_max", "m^3/s", 2.5e-5, 0, 1e-2, "backup motor pump flow limit", ISBS_FIELD(backup_motor.motor.flow_max_m3ps)},
    ParameterInfo{"backup_motor.efficiency", "-", 0.8, 0.01, 1, "backup motor-pump efficiency", ISBS_FIELD(backup_motor.motor.efficiency)},
    ParameterInfo{"motors.p_floor", "Pa", 1e6, 1e3, 1e9, "motor flow law: eta P_max / max(p_s, p_floor)", ISBS_FIELD(motors.pressure_floor_pa)},
    ParameterInfo{"central.t_switch", "s", 0.2, 0, 100, "selector valve connects the central system this long after the monitor trips", ISBS_FIELD(central.switch_time_s)},
    ParameterInfo{"central.p_supply", "Pa", 20.7e6, 0, 1e9, "central hydraulic supply pressure", ISBS_FIELD(central.supply_pressure_pa)},
    ParameterInfo{"central.line_gain", "m^3/(s*sqrt(Pa))", 1e-8, 0, 1e-5, "central line orifice gain", ISBS_FIELD(central.line_gain_m3pssqrtpa)},

    ParameterInfo{"run.v0", "m/s", 80, 0.1, 1e3, "touchdown ground speed", ISBS_FIELD(run.touchdown_speed_mps)},
    ParameterInfo{"run.v_stop", "m/s", 0.3, 1e-3, 100, "'stopped' threshold", ISBS_FIELD(run.stop_speed_mps)},
    ParameterInfo{"run.t_max", "s", 120, 0.01, 1e6, "give-up time", ISBS_FIELD(run.max_time_s)},
    ParameterInfo{"run.x_max", "m", 0, 0, 1e6, "the run ends as an overrun once x passes this; 0: no limit", ISBS_FIELD(run.max_distance_m)},
    ParameterInfo{"run.hold_speed_time", "s", 0, 0, 1e5, "v is held at v0 until this time (test-bench drum); 0: none", ISBS_FIELD(run.hold_speed_time_s)},

    ParameterInfo{"metrics.lock_slip", "-", 0.95, 0.1, 1, "a wheel counts as locked at true slip >= this, while anti-skid is on", ISBS_FIELD(metrics.lock_slip)},
    ParameterInfo{"metrics.accumulator_supply_v_max", "m/s", 30, 0, 1e3, "accumulator-supply speed: only ticks below this ground speed", ISBS_FIELD(metrics.accumulator_supply_max_speed_mps)},
    ParameterInfo{"metrics.accumulator_supply_p", "Pa", 19.5e6, 0, 1e9, "accumulator-supply speed: first such tick with p_s below this", ISBS_FIELD(metrics.accumulator_supply_pressure_pa)},

    ParameterInfo{"sizing.stop_time", "s", 32.5, 0.1, 1e4, "sizing: uniform-deceleration stop time T from v0 (paper Fig. 6)", ISBS_FIELD(sizing.stop_time_s)},
    ParameterInfo{"sizing.brake_flow", "m^3/s", 1e-6, 0, 1e-2, "sizing: rated (mean) brake-actuator flow Q_b", ISBS_FIELD(sizing.brake_flow_m3ps)},
    ParameterInfo{"sizing.p_min", "Pa", 6e6, 1e3, 1e9, "sizing: lowest accumulator pressure allowed (the rated brake pressure)", ISBS_FIELD(sizing.min_pressure_pa)},

    ParameterInfo{"solver.rtol", "-", 1e-2, 1e-12, 0.5, "integrator relative tolerance", ISBS_FIELD(solver.rtol)},
    ParameterInfo{"solver.atol_fraction", "-", 1e-3, 1e-15, 1, "absolute tolerance as a fraction of each state's scale", ISBS_FIELD(solver.atol_fraction)},
    ParameterInfo{"solver.jacobian_max_age", "steps", 20, 1, 1e6, "steps a Jacobian and its factorisation are reused for", ISBS_FIELD(solver.jacobian_max_age), ParameterKind::count},
};
// clang-format on

#undef ISBS_FIELD

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

/// Edit distance to a full key, or (one more) to its last component: "mass" finds "aircraft.mass".
std::size_t key_distance(std::string_view given, std::string_view key) {
    const std::string_view leaf = key.substr(key.rfind('.') + 1);
    return std::min(edit_distance(given, key), edit_distance(given, leaf) + 1);
}

}  // namespace

std::span<const ParameterInfo> parameter_table() { return kTable; }

const ParameterInfo* find_parameter(std::string_view key) {
    for (const auto& info : kTable)
        if (info.key == key) return &info;
    return nullptr;
}


std::string nearest_parameter_key(std::string_view key) {
    const ParameterInfo* best = &kTable.front();
    std::size_t best_distance = key_distance(key, best->key);
    for (const auto& info : kTable) {
        const std::size_t d = key_distance(key, info.key);
        if (d < best_distance) {
            best = &info;
            best_distance = d;
        }
    }
    return std::string(best->key);
}

const ParameterInfo& require_parameter(std::string_view key, const InputLocation& where) {
    if (const ParameterInfo* info = find_parameter(key)) return *info;
    InputLocation at = where;
    at.key = std::string(key);
    throw InputError(at, "unknown parameter key (did you mean '" + nearest_parameter_key(key) +
                             "'? `isbs params` lists them all)");
}

Parameters default_parameters() {
    Parameters p{};
    for (const auto& info : kTable) info.field(p) = info.default_value;
    return p;
}

std::string range_text(const ParameterInfo& info) {
    std::string unit = info.unit == "-" ? "" : " " + std::string(info.unit);
    return "allowed range [" + shortest_text(info.min_value) + ", " + shortest_text(info.max_value) + "]" + unit;
}

void set_parameter(Parameters& p, std::string_view key, double value, const InputLocation& where) {
    const ParameterInfo& info = require_parameter(key, where);
    if (!std::isfinite(value) || value < info.min_value || value > info.max_value) {
        InputLocation at = where;
        at.key = std::string(key);
        throw InputError(at, "value " + shortest_text(value) + " out of range: " + range_text(info));
    }
    if (info.kind == ParameterKind::count && value != std::floor(value)) {
        InputLocation at = where;
        at.key = std::string(key);
        throw InputError(at, "value " + shortest_text(value) + " is not a whole number (" + std::string(info.unit) + ")");
    }
    info.field(p) = value;
}

}  // namespace isbs
