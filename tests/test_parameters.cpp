// The one parameter table: complete, consistent, and strict about input.

#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "parameter_table.h"

using namespace isbs;

TEST_CASE("every key of the paper-sim reference set is in the table with its reference value", "[parameters]") {
    const std::pair<const char*, double> reference[] = {
        {"env.g", 9.81}, {"env.rho", 1.225}, {"aircraft.mass", 5600}, {"aircraft.wing_area", 30},
        {"aircraft.cd", 0.09}, {"aircraft.cl", 0.30}, {"aircraft.f0", 0.010}, {"aircraft.f1", 5e-5},
        {"wheel.radius", 0.56}, {"wheel.inertia", 40}, {"runway.B", 10}, {"runway.C", 1.9}, {"runway.D", 0.232},
        {"runway.E", 0.97}, {"brake.torque_gain", 1.1e-3}, {"brake.p_return", 0.3e6}, {"brake.omega_eps", 0.2},
        {"pump.displacement", 0.85e-6}, {"pump.gear_ratio", 4.7}, {"pump.eta_v", 0.92}, {"pump.eta_m", 0.90},
        {"pump.p_set", 21e6}, {"pump.dp_reg", 0.6e6}, {"pump.tau_swash", 0.03}, {"relief.p_crack", 21.3e6},
        {"relief.gain", 5e-10}, {"supply.line_volume", 0.05e-3}, {"fluid.bulk_modulus", 1.2e9},
        {"accumulator.gas_volume", 0.027e-3}, {"accumulator.precharge", 5e6}, {"accumulator.kappa", 1.4},
        {"servo.pilot_leak", 3.2e-13}, {"servo.flow_gain", 2.0e-8}, {"servo.tau", 0.004}, {"servo.k_fb", 4},
        {"servo.p_fbref", 21e6}, {"servo.dp_eps", 1e4}, {"actuator.volume", 0.02e-3}, {"actuator.gap_volume", 6e-6},
        {"actuator.p_contact", 0.8e6}, {"actuator.compliance", 2.0e-14}, {"actuator.leak", 0},
        {"actuator.contact_width", 0.1e6}, {"controller.period", 0.005}, {"controller.v_brake", 75},
        {"controller.slip_ref", 0.15}, {"controller.q1", 1.6e5}, {"controller.q2", 800}, {"controller.r", 1},
        {"controller.p_cmd_max", 12e6}, {"controller.v_antiskid_off", 2}, {"controller.p_hold", 6e6},
        {"controller.brake_start_time", -1}, {"aircraft.fixed_load", 0}, {"run.hold_speed_time", 0},
        {"run.v0", 80}, {"run.v_stop", 0.3}, {"run.t_max", 120},
    };
    const Parameters defaults = default_parameters();
    for (const auto& [key, value] : reference) {
        INFO(key);
        const ParameterInfo* info = find_parameter(key);
        REQUIRE(info != nullptr);
        CHECK(info->default_value == value);
        CHECK(info->get(defaults) == value);
    }
}

TEST_CASE("keys are unique, defaults lie in their ranges, every entry has a unit and a doc", "[parameters]") {
    std::set<std::string> keys;
    const Parameters defaults = default_parameters();
    for (const auto& info : parameter_table()) {
        INFO(info.key);
        CHECK(keys.insert(std::string(info.key)).second);
        CHECK(info.min_value <= info.default_value);
        CHECK(info.default_value <= info.max_value);
        CHECK_FALSE(info.unit.empty());
        CHECK_FALSE(info.doc.empty());
        CHECK(info.get(defaults) == info.default_value);
    }
}

TEST_CASE("each key addresses its own field", "[parameters]") {
    Parameters p = default_parameters();
    for (const auto& info : parameter_table()) info.field(p) = 0.0;
    int index = 1;
    for (const auto& info : parameter_table()) info.field(p) = index++;
    index = 1;
    for (const auto& info : parameter_table()) {
        INFO(info.key);
        CHECK(info.get(p) == index++);
    }
}

TEST_CASE("setting a value out of range names the key, the range and the unit", "[parameters]") {
    Parameters p = default_parameters();
    try {
        set_parameter(p, "aircraft.mass", -5, {});
        FAIL("no error");
    } catch (const InputError& error) {
        CHECK(std::string(error.what()) == "aircraft.mass: value -5 out of range: allowed range [1, 1e+06] kg");
    }
    CHECK(p.aircraft.mass_kg == 5600);
}

TEST_CASE("an unknown key suggests the nearest one", "[parameters]") {
    CHECK(nearest_parameter_key("aircraft.mas") == "aircraft.mass");
    CHECK(nearest_parameter_key("pump.dispacement") == "pump.displacement");
    try {
        require_parameter("wheel.raduis", {});
        FAIL("no error");
    } catch (const InputError& error) {
        CHECK_THAT(error.what(), Catch::Contains("did you mean 'wheel.radius'"));
    }
}
