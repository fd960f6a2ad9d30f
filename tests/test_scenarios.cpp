// Scenario files: the built-ins, the shipped files, and strict parsing.

#include <catch2/catch.hpp>

#include <fstream>

#include "cli_runner.h"
#include "input_error.h"
#include "parameter_table.h"
#include "scenario.h"

using namespace isbs;

namespace {

std::string message_of(const std::string& toml) {
    try {
        parse_scenario(toml, "my.toml");
    } catch (const InputError& error) {
        return error.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("paper-sim is the parameter table's defaults", "[scenario]") {
    const Scenario s = load_scenario("paper-sim");
    CHECK(s.name == "paper-sim");
    for (const auto& info : parameter_table()) CHECK(info.get(s.parameters) == info.default_value);
}

TEST_CASE("paper-bench is paper-sim with the bench's load, drum and braking start", "[scenario]") {
    const Parameters p = load_scenario("paper-bench").parameters;
    CHECK(p.aircraft.fixed_load_n == 50e3);
    CHECK(p.aircraft.lift_coefficient == 0);
    CHECK(p.aircraft.drag_coefficient == 0);
    CHECK(p.runway.D == 0.32);
    CHECK(p.run.hold_speed_time_s == 3.0);
    CHECK(p.controller.brake_start_time_s == 3.0);
    CHECK(p.aircraft.mass_kg == 5600);
}

TEST_CASE("the shipped scenario files load to the same parameters as the built-ins", "[scenario]") {
    for (const auto& name : builtin_scenario_names()) {
        INFO(name);
        const Scenario from_file = load_scenario(std::string(ISBS_SOURCE_DIR) + "/scenarios/" + name + ".toml");
        const Scenario builtin = load_scenario(name);
        CHECK(from_file.name == builtin.name);
        for (const auto& info : parameter_table()) CHECK(info.get(from_file.parameters) == info.get(builtin.parameters));
    }
}

TEST_CASE("a scenario file sets nested and dotted keys", "[scenario]") {
    const Scenario s = parse_scenario("name = \"x\"\n[aircraft]\nmass = 6000\n[pump]\np_set = 20e6\n", "my.toml");
    CHECK(s.parameters.aircraft.mass_kg == 6000);
    CHECK(s.parameters.pump.set_pressure_pa == 20e6);
}

TEST_CASE("scenario file errors name the file, line, column and key", "[scenario][errors]") {
    // An unknown key is reported at the key, a bad value at the value.
    CHECK(message_of("name = \"x\"\n[aircraft]\nmas = 6000\n") ==
          "my.toml:3:1: aircraft.mas: unknown parameter key (did you mean 'aircraft.mass'? `isbs params` lists them all)");
    CHECK(message_of("name = \"x\"\n[aircraft]\nmass = -1\n") ==
          "my.toml:3:8: aircraft.mass: value -1 out of range: allowed range [1, 1e+06] kg");
    CHECK(message_of("name = \"x\"\n[aircraft]\nmass = \"heavy\"\n") == "my.toml:3:8: aircraft.mass: expected a number");
    CHECK(message_of("name = \"x\"\nmass = 3\n") ==
          "my.toml:2:1: mass: unknown parameter key (did you mean 'aircraft.mass'? `isbs params` lists them all)");
    CHECK(message_of("[aircraft]\nmass = 6000\n") == "my.toml:1: name: a scenario needs a name");
    CHECK_THAT(message_of("name = \"x\"\n[aircraft\n"), Catch::StartsWith("my.toml:2:10: TOML syntax error"));
}

TEST_CASE("an unknown scenario lists the built-ins", "[scenario][errors]") {
    try {
        load_scenario("paper-simm");
        FAIL("no error");
    } catch (const InputError& error) {
        CHECK(std::string(error.what()) ==
              "--scenario: unknown scenario 'paper-simm': not a built-in (paper-bench, paper-sim) and no such file");
    }
}

TEST_CASE("set overrides parse key=value strictly", "[scenario][errors]") {
    Parameters p = default_parameters();
    apply_override(p, "aircraft.mass=6100");
    CHECK(p.aircraft.mass_kg == 6100);
    CHECK_THROWS_WITH(apply_override(p, "aircraft.mass"), "--set: expected key=value, got 'aircraft.mass'");
    CHECK_THROWS_WITH(apply_override(p, "aircraft.mass=6e3x"), "aircraft.mass: '6e3x' is not a number");
    CHECK_THROWS_WITH(apply_override(p, "aircraft.mass="), "aircraft.mass: '' is not a number");
    CHECK_THROWS_WITH(apply_override(p, "aircraft.mass=nan"), "aircraft.mass: 'nan' is not a number");
}
