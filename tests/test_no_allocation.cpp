// The per-landing loop allocates no heap memory after set-up: every operator new
// of this executable is counted.

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "landing.h"
#include "scenario.h"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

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

TEST_CASE("the allocation counter sees allocations", "[performance][allocation]") {
    const long before = allocations.load();
    auto* vector = new std::vector<double>(100);
    CHECK(allocations.load() - before >= 1);
    delete vector;
}
