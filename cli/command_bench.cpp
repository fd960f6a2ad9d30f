// `isbs bench`: landings per second of one scenario, on T threads, W landings at a
// time in SIMD lanes — and, with --compare, the same landings one at a time too.

#include <omp.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "batch_landing.h"
#include "command_options.h"
#include "commands.h"
#include "json_text.h"
#include "repeated_landings.h"
#include "scenario_options.h"

namespace isbs::cli {
namespace {

struct BenchOptions {
    ScenarioOptions scenario;
    long runs = 200;
    int threads = 1;
    int lanes = widest_lane_width();
    bool compare = false;
    bool json = false;
};

struct Timing {
    int lanes;
    double seconds;
    double per_second;
    double steps_per_landing;
};

Timing time_landings(const BenchOptions& options, const Parameters& p, int lanes) {
    const IntegratorSettings settings = integrator_settings(p);
    const ControllerDesign design = design_controller(p);
    std::atomic<long> remaining{options.runs};
    long steps = 0;
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(options.threads) reduction(+ : steps)
    {
        RepeatedLandings queue(p, remaining);
        run_landings(lanes, design, settings, queue);
        steps += queue.accepted_steps;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto runs = static_cast<double>(options.runs);
    return {lanes, seconds, runs / seconds, static_cast<double>(steps) / runs};
}

int run_bench(const BenchOptions& options) {
    const Scenario scenario = options.scenario.load();
    const Parameters& p = scenario.parameters;
    std::vector<Timing> timings;
    if (options.compare && options.lanes != 1) timings.push_back(time_landings(options, p, 1));
    timings.push_back(time_landings(options, p, options.lanes));
    const Timing& last = timings.back();

    if (options.json) {
        nlohmann::ordered_json j;
        j["scenario"] = scenario.name;
        j["runs"] = options.runs;
        j["threads"] = options.threads;
        j["lanes"] = last.lanes;
        j["wall_time_s"] = last.seconds;
        j["landings_per_second"] = last.per_second;
        j["landings_per_second_per_thread"] = last.per_second / options.threads;
        j["steps_per_landing"] = last.steps_per_landing;
        if (timings.size() > 1) {
            j["one_at_a_time_landings_per_second"] = timings.front().per_second;
            j["speedup_over_one_at_a_time"] = last.per_second / timings.front().per_second;
        }
        std::cout << json_text(j);
        return 0;
    }
    for (const Timing& t : timings)
        std::cout << "scenario " << scenario.name << ": " << options.runs << " landings on " << options.threads
                  << " thread(s), " << t.lanes << " lane(s), in " << t.seconds << " s\n"
                  << "landings_per_second " << t.per_second << "\n"
                  << "landings_per_second_per_thread " << t.per_second / options.threads << "\n"
                  << "steps_per_landing " << t.steps_per_landing << '\n';
    if (timings.size() > 1)
        std::cout << "speedup_over_one_at_a_time " << last.per_second / timings.front().per_second << '\n';
    return 0;
}

}  // namespace

Command add_bench(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    options->scenario.add_to(app);
    app.add_option("--runs", options->runs, "number of landings")->check(CLI::PositiveNumber)->capture_default_str();
    add_threads_option(app, options->threads, "OpenMP threads (default 1)");
    add_lanes_option(app, options->lanes);
    app.add_flag("--compare", options->compare, "time the same landings one at a time (--lanes 1) first, and the ratio");
    app.add_flag("--json", options->json, "print the result as one JSON object");
    return [options] { return run_bench(*options); };
}

}  // namespace isbs::cli
