// Landings per second per core on paper-sim, for the default integrator and the
// alternatives it was chosen over, with each variant's stop-distance error against
// the tight-tolerance reference, and the default at every SIMD lane width.
// Run: build/bench/isbs_bench_landing

#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>

#include "batch_landing.h"
#include "landing.h"
#include "repeated_landings.h"
#include "plant.h"
#include "scenario.h"

using namespace isbs;

namespace {

const Parameters& paper_sim() {
    static const Parameters p = load_scenario("paper-sim").parameters;
    return p;
}

double reference_distance_m() {
    static const double distance = [] {
        LandingWorkspace workspace;
        const Parameters& p = paper_sim();
        return simulate_landing(p, design_controller(p), reference_integrator_settings(), workspace).stop_distance_m;
    }();
    return distance;
}

void run_landings(benchmark::State& state, const IntegratorSettings& settings) {
    const Parameters& p = paper_sim();
    const ControllerDesign design = design_controller(p);
    LandingWorkspace workspace;
    LandingResult result;
    for (auto _ : state) {
        result = simulate_landing(p, design, settings, workspace);
        benchmark::DoNotOptimize(result);
    }
    state.counters["landings_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                          benchmark::Counter::kIsRate);
    state.counters["steps"] = static_cast<double>(result.integrator.accepted_steps);
    state.counters["rhs_evals"] = static_cast<double>(result.integrator.rhs_evaluations);
    const double rel = std::fabs(result.stop_distance_m / reference_distance_m() - 1.0);
    state.counters["rel_error"] = rel;
}

IntegratorSettings variant(const RosenbrockTableau& method, double rtol, int jacobian_max_age) {
    IntegratorSettings settings = integrator_settings(paper_sim(), method);
    settings.rtol = rtol;
    settings.jacobian_max_age = jacobian_max_age;
    return settings;
}

void BM_Default_ROS2_W(benchmark::State& state) { run_landings(state, integrator_settings(paper_sim())); }
void BM_ROS2_FreshJacobian(benchmark::State& state) { run_landings(state, variant(kRos2, 1e-2, 1)); }
void BM_ROS2_W_rtol1e3(benchmark::State& state) { run_landings(state, variant(kRos2, 1e-3, 20)); }
void BM_ROS3P_rtol1e2(benchmark::State& state) { run_landings(state, variant(kRos3p, 1e-2, 1)); }
void BM_ROS3P_rtol1e4(benchmark::State& state) { run_landings(state, variant(kRos3p, 1e-4, 1)); }
void BM_Reference_ROS3P_rtol1e9(benchmark::State& state) { run_landings(state, reference_integrator_settings()); }

/// The default settings, W landings at a time in SIMD lanes (W = 1: one at a time, the
/// same loop): the same bits, landings/s per core.
void BM_Batched(benchmark::State& state) {
    const Parameters& p = paper_sim();
    const ControllerDesign design = design_controller(p);
    const IntegratorSettings settings = integrator_settings(p);
    const int width = static_cast<int>(state.range(0));
    if (!lane_width_available(width)) {
        state.SkipWithError("this CPU does not run this lane width");
        return;
    }
    constexpr long kLandingsPerIteration = 64;
    for (auto _ : state) {
        std::atomic<long> remaining{kLandingsPerIteration};
        RepeatedLandings queue(p, remaining);
        run_landings(width, design, settings, queue);
        benchmark::DoNotOptimize(queue.last);
    }
    state.counters["landings_per_s"] = benchmark::Counter(
        static_cast<double>(state.iterations() * kLandingsPerIteration), benchmark::Counter::kIsRate);
}

/// One right-hand-side evaluation at a mid-braking state.
void BM_Derivatives(benchmark::State& state) {
    const Parameters& p = paper_sim();
    State y = initial_state(p);
    y << 600, 40, 40 * 0.85 / p.wheel.radius_m, 20e6, 6e6, 0.01, 0.3;
    PlantInputs inputs;
    inputs.pressure_command_pa = 6e6;
    inputs.shutoff_open = true;
    for (auto _ : state) {
        benchmark::DoNotOptimize(y);
        State rates = derivatives(p, y, inputs);
        benchmark::DoNotOptimize(rates);
    }
}

}  // namespace

BENCHMARK(BM_Default_ROS2_W)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ROS2_FreshJacobian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ROS2_W_rtol1e3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ROS3P_rtol1e2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ROS3P_rtol1e4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reference_ROS3P_rtol1e9)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Batched)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Derivatives);
BENCHMARK_MAIN();
