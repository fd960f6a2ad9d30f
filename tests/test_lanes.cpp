// Batched landings (batch_landing.h) are the landings one at a time, bit for bit, at
// every lane width this CPU runs; and the plant's closed-form Jacobian is its
// derivative.

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <regex>

#include "campaign_test_support.h"
#include "lane_test_support.h"
#include "plant.h"

using namespace isbs;

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || same_bits(*a, *b));
}

std::string without_provenance(const std::string& text) {
    return std::regex_replace(text, std::regex("\"provenance\": \\{[^}]*\\}"), "");
}

void check_same(const LandingResult& a, const LandingResult& b) {
    CHECK(a.status == b.status);
    CHECK(a.stopped == b.stopped);
    CHECK(same_bits(a.stop_time_s, b.stop_time_s));
    CHECK(same_bits(a.stop_distance_m, b.stop_distance_m));
    CHECK(same_bits(a.brake_start_time_s, b.brake_start_time_s));
    CHECK(same_bits(a.brake_time_s, b.brake_time_s));
    CHECK(same_bits(a.brake_distance_m, b.brake_distance_m));
    CHECK(same_bits(a.supply_pressure_peak_pa, b.supply_pressure_peak_pa));
    CHECK(same_bits(a.supply_pressure_at_stop_pa, b.supply_pressure_at_stop_pa));
    CHECK(same_bits(a.supply_pressure_min_braking_pa, b.supply_pressure_min_braking_pa));
    CHECK(same_bits(a.brake_pressure_median_pa, b.brake_pressure_median_pa));
    CHECK(same_bits(a.brake_pressure_max_pa, b.brake_pressure_max_pa));
    CHECK(same_bits(a.brake_pressure_min_antiskid_pa, b.brake_pressure_min_antiskid_pa));
    CHECK(same_bits(a.slip_mean, b.slip_mean));
    CHECK(same_bits(a.slip_max, b.slip_max));
    CHECK(same_bits(a.wheel_lock_time_s, b.wheel_lock_time_s));
    CHECK(same_bits(a.pump_torque_max_nm, b.pump_torque_max_nm));
    CHECK(same_bits(a.accumulator_supply_speed_mps, b.accumulator_supply_speed_mps));
    CHECK(same_bits(a.pump_energy_j, b.pump_energy_j));
    CHECK(a.integrator.accepted_steps == b.integrator.accepted_steps);
    CHECK(a.integrator.rejected_steps == b.integrator.rejected_steps);
    CHECK(a.integrator.jacobians == b.integrator.jacobians);
    CHECK(a.integrator.factorizations == b.integrator.factorizations);
    CHECK(a.integrator.rhs_evaluations == b.integrator.rhs_evaluations);
}

}  // namespace

TEST_CASE("every lane width gives each landing the bits of the landing alone", "[lanes]") {
    // paper-sim as docs/model.md §12 checks it (so the accuracy tests of the one-landing path
    // hold at every width) and paper-bench's plant (drum hold, fixed load), then 37 varied
    // runs: not a multiple of any width, so lanes refill and idle at different ticks.
    std::vector<RunSpec> runs = test::varied_runs(37);
    for (const char* scenario : {"paper-bench", "paper-sim"}) {
        RunSpec spec;
        spec.plant = load_scenario(scenario).parameters;
        runs.insert(runs.begin(), spec);
    }
    const Parameters& nominal = runs.front().plant;
    const ControllerDesign design = design_controller(nominal);
    const IntegratorSettings settings = integrator_settings(nominal);

    std::vector<LandingResult> alone;
    std::vector<std::optional<double>> trips;
    for (const RunSpec& spec : runs) {
        LandingWorkspace workspace;
        const RunOutcome outcome = simulate_run(spec, design, settings, workspace);
        alone.push_back(outcome.landing);
        trips.push_back(outcome.monitor_trip_time_s);
    }
    int statuses = 0;
    for (const LandingResult& r : alone) statuses |= 1 << static_cast<int>(r.status);
    CHECK((statuses & (1 << static_cast<int>(LandingStatus::ok))) != 0);
    CHECK((statuses & (1 << static_cast<int>(LandingStatus::not_stopped))) != 0);  // the sheared pump alone

    const std::vector<int> widths = available_lane_widths();
    CHECK(widths.front() == 1);
    for (const int width : widths) {
        INFO("lane width " << width);
        test::RunQueue queue(runs, design.nominal.controller.period_s);
        run_landings(width, design, settings, queue);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            INFO("run " << i);
            check_same(queue.results[i], alone[i]);
            CHECK(same_bits(queue.monitor_trips[i], trips[i]));
        }
    }
}

TEST_CASE("the reference mode (ROS3P, fresh Jacobian) gives the same bits in lanes too", "[lanes]") {
    const std::vector<RunSpec> runs = test::varied_runs(5);
    const ControllerDesign design = design_controller(runs.front().plant);
    const IntegratorSettings settings = reference_integrator_settings();
    for (const int width : available_lane_widths()) {
        INFO("lane width " << width);
        test::RunQueue queue(runs, design.nominal.controller.period_s);
        run_landings(width, design, settings, queue);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            LandingWorkspace workspace;
            check_same(queue.results[i], simulate_run(runs[i], design, settings, workspace).landing);
        }
    }
}

TEST_CASE("the plant's closed-form Jacobian equals central differences", "[lanes][jacobian]") {
    std::mt19937_64 generator(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Parameters base = load_scenario("paper-sim").parameters;
    for (int trial = 0; trial < 300; ++trial) {
        Parameters p = base;
        PlantInputs u;
        u.shutoff_open = unit(generator) < 0.8;
        u.pressure_command_pa = 12e6 * unit(generator);
        u.modifiers.pump_drive_intact = unit(generator) < 0.8;
        u.modifiers.pilot_leak_factor = 1 + 3 * unit(generator);
        u.modifiers.extra_supply_leak_m3pspa = unit(generator) < 0.2 ? 1e-12 : 0.0;
        u.modifiers.motor_on = unit(generator) < 0.3;
        u.modifiers.motor = {3000, 2e-5, 0.8};
        u.modifiers.central_connected = unit(generator) < 0.3;
        u.modifiers.central = {21e6, 2e-8};
        if (trial % 3 == 0) p.aircraft.fixed_load_n = 5e4;
        State y;
        y << 300 * unit(generator), 5 + 60 * unit(generator), 0, 2e6 + 20e6 * unit(generator),
            0.2e6 + 12e6 * unit(generator), -0.9 + 1.8 * unit(generator), unit(generator);
        y[kWheelSpeed] = y[kGroundSpeed] * (0.6 + 0.4 * unit(generator)) / p.wheel.radius_m;
        INFO("trial " << trial << " y = " << y.transpose());

        const PlantOf<double> plant = plant_of(p);
        const PlantInputsOf<double> inputs = inputs_of(u);
        MatrixOf<double> J;
        plant_jacobian(plant, to_array(y), inputs, J);
        const State scales = state_scales(p);
        for (int column = 0; column < kStateSize; ++column) {
            const double h = 1e-6 * std::max(std::fabs(y[column]), scales[column]);
            State up = y, down = y;
            up[column] += h;
            down[column] -= h;
            const State difference = (derivatives(p, up, u) - derivatives(p, down, u)) / (up[column] - down[column]);
            for (int row = 0; row < kStateSize; ++row) {
                const double analytic = J[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
                // Relative to the size of the rate's column entries (each row's own scale).
                const double size = std::fabs(difference[row]) + 1e-9 * scales[row] / scales[column];
                INFO("row " << row << " column " << column << ": analytic " << analytic << ", differences "
                            << difference[row]);
                CHECK(std::fabs(analytic - difference[row]) <= 1e-4 * size);
            }
        }
    }
}

TEST_CASE("a campaign's outputs are the same bytes at every lane width and thread count", "[lanes][campaigns]") {
    for (const char* campaign : {"determinism.toml", "stratified.toml"}) {
        INFO(campaign);
        const std::string dir = test::make_temp_dir();
        REQUIRE(test::run_isbs("run " + test::test_campaign(campaign) + " --out one --lanes 1 --threads 1", dir)
                    .exit_code == 0);
        const std::string runs = test::read_text(dir + "/one/runs.csv");
        const std::string summary = without_provenance(test::read_text(dir + "/one/summary.json"));
        for (const int width : available_lane_widths())
            for (const int threads : {1, 2}) {
                INFO("--lanes " << width << " --threads " << threads);
                const std::string out = "w" + std::to_string(width) + "t" + std::to_string(threads);
                REQUIRE(test::run_isbs("run " + test::test_campaign(campaign) + " --out " + out + " --lanes " +
                                           std::to_string(width) + " --threads " + std::to_string(threads),
                                       dir)
                            .exit_code == 0);
                CHECK(test::read_text(dir + "/" + out + "/runs.csv") == runs);
                CHECK(without_provenance(test::read_text(dir + "/" + out + "/summary.json")) == summary);
            }
    }
}

TEST_CASE("the lane width option accepts only the widths this CPU runs", "[lanes][errors]") {
    const std::string dir = test::make_temp_dir();
    for (const char* bad : {"3", "16", "0", "x", "-2"}) {
        INFO("--lanes " << bad);
        const auto result = test::run_isbs(std::string("bench --runs 1 --lanes ") + bad, dir);
        CHECK(result.exit_code == 2);
        CHECK_THAT(result.err, Catch::Contains("lane widths this CPU runs"));
    }
}
