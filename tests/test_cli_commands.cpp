// The isbs commands end to end, each run from a fresh directory.

#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "parameter_table.h"

using isbs::test::read_text;
using isbs::test::run_isbs;

TEST_CASE("cli: --help and --version", "[cli]") {
    const auto help = run_isbs("--help");
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("simulate") && Catch::Contains("params") && Catch::Contains("size"));
    const auto version = run_isbs("--version");
    CHECK(version.exit_code == 0);
    CHECK_THAT(version.out, Catch::StartsWith("isbs "));
    const auto simulate_help = run_isbs("simulate --help");
    CHECK(simulate_help.exit_code == 0);
    CHECK_THAT(simulate_help.out, Catch::Contains("--trace") && Catch::Contains("--set"));
}

TEST_CASE("cli: simulate --json prints every per-landing field", "[cli]") {
    const auto run = run_isbs("simulate --json");
    REQUIRE(run.exit_code == 0);
    for (const char* field :
         {"\"scenario\": \"paper-sim\"", "\"stopped\": true", "\"status\": \"ok\"", "\"stop_time_s\"",
          "\"stop_distance_m\"", "\"brake_start_time_s\"", "\"brake_time_s\"", "\"brake_distance_m\"",
          "\"supply_pressure_peak_pa\"", "\"supply_pressure_at_stop_pa\"", "\"supply_pressure_min_braking_pa\"",
          "\"brake_pressure_median_pa\"", "\"brake_pressure_max_pa\"", "\"slip_mean\"", "\"slip_max\"",
          "\"wheel_lock_time_s\"", "\"pump_torque_max_nm\"", "\"accumulator_supply_speed_mps\"", "\"pump_energy_j\"",
          "\"integrator_steps\""}) {
        INFO(field);
        CHECK_THAT(run.out, Catch::Contains(field));
    }
}

TEST_CASE("cli: a landing that has not stopped at t_max says so", "[cli]") {
    const auto run = run_isbs("simulate --json --set run.t_max=10");
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.out, Catch::Contains("\"stopped\": false") && Catch::Contains("\"status\": \"not-stopped\""));
    CHECK_THAT(run.out, Catch::Contains("\"stop_time_s\": 10"));
}

TEST_CASE("cli: --set changes the scenario", "[cli]") {
    const auto fast = run_isbs("simulate --json --set run.v0=80");
    const auto slow = run_isbs("simulate --json --set run.v0=60 --set controller.v_brake=55");
    REQUIRE(fast.exit_code == 0);
    REQUIRE(slow.exit_code == 0);
    const auto distance = [](const std::string& json) {
        const auto at = json.find("\"stop_distance_m\": ") + 19;
        return std::stod(json.substr(at));
    };
    CHECK(distance(fast.out) > distance(slow.out) + 300);
}

TEST_CASE("cli: --trace writes a CSV of time, states, slip, torque, flow and command", "[cli]") {
    const std::string dir = isbs::test::make_temp_dir();
    const auto run = run_isbs("simulate --trace trace.csv --trace-every 10", dir);
    REQUIRE(run.exit_code == 0);
    const std::string csv = read_text(dir + "/trace.csv");
    std::istringstream lines(csv);
    std::string header, row, last;
    std::getline(lines, header);
    CHECK(header ==
          "time_s,x_m,v_mps,omega_radps,p_supply_pa,p_brake_pa,spool_x,swash_eps,slip,brake_torque_nm,"
          "pump_flow_m3ps,pressure_command_pa,braking");
    long rows = 0;
    while (std::getline(lines, row)) {
        ++rows;
        last = row;
    }
    CHECK(rows == 6644 / 10 + 2);  // every 10th of 6645 ticks and the stop tick
    CHECK_THAT(last, Catch::StartsWith("33.22,"));
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        CHECK_THAT(entry.path().filename().string(), !Catch::Contains(".tmp."));
}

TEST_CASE("cli: params lists every key with unit, value and range", "[cli]") {
    const auto run = run_isbs("params");
    REQUIRE(run.exit_code == 0);
    for (const auto& info : isbs::parameter_table()) CHECK_THAT(run.out, Catch::Contains(std::string(info.key)));
    CHECK_THAT(run.out, Catch::Contains("[1, 1e+06]"));
    const auto bench = run_isbs("params --scenario paper-bench --markdown");
    CHECK_THAT(bench.out, Catch::Contains("| `aircraft.fixed_load` | N | 50000 |"));
}

TEST_CASE("cli: size checks the scenario against the paper's method", "[cli]") {
    const auto ok = run_isbs("size");
    CHECK(ok.exit_code == 0);
    CHECK_THAT(ok.out, Catch::Contains("OK"));
    const auto small = run_isbs("size --set accumulator.gas_volume=0.01e-3");
    CHECK(small.exit_code == 1);
    CHECK_THAT(small.out, Catch::Contains("TOO SMALL"));
}

TEST_CASE("cli: bench prints landings per second", "[cli]") {
    const auto run = run_isbs("bench --runs 4 --threads 2 --json");
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.out, Catch::Contains("\"landings_per_second\"") && Catch::Contains("\"threads\": 2"));
}

TEST_CASE("cli: docs/parameters.md is the current parameter table", "[cli][docs]") {
    const auto run = run_isbs("params --markdown");
    REQUIRE(run.exit_code == 0);
    const std::string doc = read_text(std::string(ISBS_SOURCE_DIR) + "/docs/parameters.md");
    INFO("regenerate docs/parameters.md with `isbs params --markdown` (see its header)");
    CHECK_THAT(doc, Catch::EndsWith(run.out));
}

TEST_CASE("cli: simulate with a configuration, runway and faults reports them", "[cli][faults]") {
    const auto run = run_isbs(
        "simulate --json --config isbs+backup-motor --runway wet --fault pump-shaft-shear@10 --fault servo-leakage:k=2");
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.out, Catch::Contains("\"configuration\": \"isbs+backup-motor\""));
    CHECK_THAT(run.out, Catch::Contains("\"runway\": \"wet\""));
    CHECK_THAT(run.out, Catch::Contains("\"pump-shaft-shear@10\",") && Catch::Contains("\"servo-leakage:k=2\""));
    CHECK_THAT(run.out, Catch::Contains("\"monitor_trip_time_s\": 1"));
    const auto healthy = run_isbs("simulate --json");
    CHECK_THAT(healthy.out, Catch::Contains("\"monitor_trip_time_s\": null") && Catch::Contains("\"faults\": []"));
}

TEST_CASE("cli: faults lists the catalogue with parameters, units and ranges", "[cli][faults]") {
    const auto run = run_isbs("faults");
    REQUIRE(run.exit_code == 0);
    for (const char* text : {"pump-shaft-shear", "pump-wear  (latent", "d = 0.3  [0, 0.999]", "servo-leakage",
                             "k = 5  [1, 10000]", "k_stuck = 1e-12  [0, 1e-08] m^3/(s*Pa)",
                             "mode=bias,value in [-1000, 1000] rad/s", "mode=dropout", "backup-motor-fail",
                             "icy  B=4 C=2 D=0.035 E=1"})
        CHECK_THAT(run.out, Catch::Contains(text));
}

TEST_CASE("cli: configs lists the configurations and their parameters", "[cli][faults]") {
    const auto run = run_isbs("configs");
    REQUIRE(run.exit_code == 0);
    for (const char* text : {"isbs  (paper Fig. 2)", "isbs+aux-motor  (paper Fig. 3)", "aux_motor.power_max = 150 W",
                             "backup_motor.t_engage = 0.3 s", "central.p_supply = 20700000 Pa", "monitor.p_low = 9e+06 Pa",
                             "motors.p_floor"})
        CHECK_THAT(run.out, Catch::Contains(text));
}

TEST_CASE("cli: plan prints strata, landings, the zero-event bound and the wall time, and equals the run",
          "[cli][allocation]") {
    const std::string file = std::string(ISBS_SOURCE_DIR) + "/tests/campaigns/target-allocation.toml";
    const auto plan = run_isbs("plan " + file + " --json --threads 1");
    REQUIRE(plan.exit_code == 0);
    const nlohmann::json j = nlohmann::json::parse(plan.out);
    REQUIRE(j["strata"].size() == 11);
    CHECK(j["strata"][0]["label"] == "no-fault");
    CHECK(j["strata"][4]["label"] == "backup-motor-fail");
    CHECK(j["strata"][4]["inert_in"] == nlohmann::json::array({"isbs", "isbs+central"}));
    CHECK(j["strata"][3]["inert_in"] == nlohmann::json::array({"isbs"}));
    CHECK(j["strata"][6]["landings_of"]["isbs"] == "pump-shaft-shear");
    CHECK(j["landings_total"].get<long>() ==
          j["landings_per_configuration"]["isbs"].get<long>() + j["landings_per_configuration"]["isbs+central"].get<long>());
    CHECK(j["zero_event_upper_bound"]["per_landing"]["isbs+central"].get<double>() <= 5e-3);
    CHECK(j["zero_event_upper_bound"]["per_flight_hour"]["isbs+central"].get<double>() ==
          Approx(j["zero_event_upper_bound"]["per_landing"]["isbs+central"].get<double>() / 2));
    CHECK(j["estimated_wall_time_s"].get<double>() > 0);
    CHECK(j["estimate"]["sample_landings"].get<long>() > 0);

    // The run prints the same plan line first, and its summary counts the planned runs.
    const std::string dir = isbs::test::make_temp_dir();
    const auto run = run_isbs("run " + file + " --out out --threads 2", dir);
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.err, Catch::Contains("plan: 11 strata (3 inert in some configuration), " +
                                        std::to_string(j["landings_total"].get<long>()) + " landings"));
    const nlohmann::json summary = nlohmann::json::parse(read_text(dir + "/out/summary.json"));
    long runs = 0;
    for (const auto& stratum : j["strata"]) runs += stratum["runs"].get<long>();
    CHECK(summary["configurations"]["isbs"]["runs"].get<long>() == runs);

    const auto missing = run_isbs("plan " + std::string(ISBS_SOURCE_DIR) + "/tests/bad_campaigns/63-target-unreachable.toml");
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Catch::Contains("campaign.target_upper: unreachable"));
}
