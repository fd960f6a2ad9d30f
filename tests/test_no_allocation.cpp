// A run allocates no heap memory after set-up — the landing loop, the faults and
// the backup sources: every operator new of this executable is counted (all the
// replaceable forms, so that a sanitizer's own allocator never meets a mismatched
// delete).

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fault_spec.h"
#include "lane_test_support.h"
#include "landing.h"
#include "run.h"
#include "scenario.h"

namespace {
std::atomic<long> allocations{0};
}

// These replacements pair malloc with free on purpose; GCC's mismatch check cannot
// see that operator new and operator delete are both replaced here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    ++allocations;
    return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t alignment) {
    ++allocations;
    const auto align = static_cast<std::size_t>(alignment);
    if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return operator new(size, alignment); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace isbs;

TEST_CASE("a landing allocates nothing once its workspace is set up", "[performance][allocation]") {
    for (const char* name : {"paper-sim", "paper-bench"}) {
        INFO(name);
        const Parameters p = load_scenario(name).parameters;
        const ControllerDesign design = design_controller(p);
        const IntegratorSettings settings = integrator_settings(p);
        LandingWorkspace workspace;
        const LandingResult first = simulate_landing(p, design, settings, workspace);

        const long before = allocations.load();
        const LandingResult second = simulate_landing(p, design, settings, workspace);
        CHECK(allocations.load() - before == 0);
        CHECK(second.stop_distance_m == first.stop_distance_m);
        CHECK(second.stop_distance_m > 1000.0);
        REQUIRE(second.stopped);
    }
}

TEST_CASE("a whole run with faults and a backup source allocates nothing once set up", "[performance][allocation]") {
    const Parameters p = load_scenario("paper-sim").parameters;
    const ControllerDesign design = design_controller(p);
    const IntegratorSettings settings = integrator_settings(p);
    LandingWorkspace workspace;
    RunSpec spec;
    spec.plant = p;
    spec.runway = "wet";
    spec.configuration = Configuration::central;
    for (const char* text : {"pump-shaft-shear@8", "servo-leakage:k=3@2", "accumulator-precharge-loss:f=0.5",
                             "wheel-speed-sensor:mode=stuck@20", "ground-speed-sensor:mode=bias,value=1@5",
                             "central-hydraulic-loss@30"})
        spec.faults.push_back(parse_fault_spec(text));
    const RunOutcome first = simulate_run(spec, design, settings, workspace);

    const long before = allocations.load();
    const RunOutcome second = simulate_run(spec, design, settings, workspace);
    CHECK(allocations.load() - before == 0);
    CHECK(second.landing.stop_distance_m == first.landing.stop_distance_m);
    CHECK(second.monitor_trip_time_s.has_value());  // the monitor tripped: the central line was used
}

TEST_CASE("batched landings allocate nothing per landing once set up, at every lane width", "[performance][allocation]") {
    const std::vector<RunSpec> runs = test::varied_runs(12);
    const ControllerDesign design = design_controller(runs.front().plant);
    const IntegratorSettings settings = integrator_settings(runs.front().plant);
    for (const int width : available_lane_widths()) {
        INFO("lane width " << width);
        test::RunQueue queue(runs, design.nominal.controller.period_s);
        run_landings(width, design, settings, queue);  // the lanes' workspaces grow here
        const auto allocations_for = [&](std::size_t laps) {
            queue.rewind();
            queue.laps = laps;
            const long before = allocations.load();
            run_landings(width, design, settings, queue);
            return allocations.load() - before;
        };
        // 12 and 36 landings: what run_landings allocates is its set-up (the lanes' kernel), none per landing.
        const long twelve = allocations_for(1);
        const long thirty_six = allocations_for(3);
        CHECK(thirty_six == twelve);
        CHECK(twelve <= 1);
    }
}

TEST_CASE("the allocation counter sees allocations", "[performance][allocation]") {
    const long before = allocations.load();
    auto* vector = new std::vector<double>(100);
    CHECK(allocations.load() - before >= 1);
    delete vector;
}
