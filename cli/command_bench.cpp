// `isbs bench`: landings per second of one scenario, on T threads.

#include <omp.h>

#include <chrono>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "command_options.h"
#include "commands.h"
#include "landing.h"
#include "scenario_options.h"

namespace isbs::cli {
namespace {

struct BenchOptions {
    ScenarioOptions scenario;
    long runs = 200;
    int threads = 1;
    bool json = false;
};

int run_bench(const BenchOptions& options) {
    const Scenario scenario = options.scenario.load();
    const Parameters& p = scenario.parameters;
    const IntegratorSettings settings = integrator_settings(p);
    const ControllerDesign design = design_controller(p);

    long steps = 0;
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(options.threads) reduction(+ : steps)
    {
        LandingWorkspace workspace;
#pragma omp for schedule(dynamic)
        for (long run = 0; run < options.runs; ++run)
            steps += simulate_landing(p, design, settings, workspace).integrator.accepted_steps;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double per_second = static_cast<double>(options.runs) / seconds;

    if (options.json) {
        nlohmann::ordered_json j;
        j["scenario"] = scenario.name;
        j["runs"] = options.runs;
        j["threads"] = options.threads;
        j["wall_time_s"] = seconds;
        j["landings_per_second"] = per_second;
        j["landings_per_second_per_thread"] = per_second / options.threads;
        j["steps_per_landing"] = static_cast<double>(steps) / static_cast<double>(options.runs);
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << "scenario " << scenario.name << ": " << options.runs << " landings on " << options.threads
                  << " thread(s) in " << seconds << " s\n"
                  << "landings_per_second " << per_second << "\n"
                  << "landings_per_second_per_thread " << per_second / options.threads << "\n"
                  << "steps_per_landing " << static_cast<double>(steps) / static_cast<double>(options.runs) << '\n';
    }
    return 0;
}

}  // namespace

Command add_bench(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    options->scenario.add_to(app);
    app.add_option("--runs", options->runs, "number of landings")->check(CLI::PositiveNumber)->capture_default_str();
    add_threads_option(app, options->threads, "OpenMP threads (default 1)");
    app.add_flag("--json", options->json, "print the result as one JSON object");
    return [options] { return run_bench(*options); };
}

}  // namespace isbs::cli
