// The kinematic lower bound on a stop distance (stop_distance_bound.h): its closed
// form against a numerical integration of the bounding ODE, its drag-free limit, and
// that no simulated landing, with or without faults, stops short of it.

#include <catch2/catch.hpp>

#include <cmath>

#include "fault_catalogue.h"
#include "fault_spec.h"
#include "parameter_table.h"
#include "run.h"
#include "runway_conditions.h"
#include "scenario.h"
#include "stop_distance_bound.h"

using namespace isbs;

namespace {

Parameters paper_sim() { return load_scenario("paper-sim").parameters; }

/// x from v0 to v_stop of M dv/dt = −(F + k v²), by dx = −M v dv / (F + k v²) on a fine grid.
double integrated_bound_m(const Parameters& p) {
    const double force_n = p.runway.D * p.aircraft.mass_kg * p.env.gravity_mps2;
    const double k = 0.5 * p.env.air_density_kgpm3 * p.aircraft.drag_coefficient * p.aircraft.wing_area_m2;
    const double v0 = p.run.touchdown_speed_mps, v1 = p.run.stop_speed_mps;
    const int steps = 200000;
    const double dv = (v0 - v1) / steps;
    double x = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double v = v1 + (i + 0.5) * dv;  // midpoint rule
        x += p.aircraft.mass_kg * v * dv / (force_n + k * v * v);
    }
    return x;
}

}  // namespace

TEST_CASE("the stop-distance bound is the integral of the peak-friction-and-drag deceleration", "[bound]") {
    Parameters p = paper_sim();
    CHECK(stop_distance_lower_bound_m(p) == Approx(integrated_bound_m(p)).epsilon(1e-8));
    p.aircraft.drag_coefficient = 0.0;  // no drag: v0² − v_stop² over 2 D g
    const double expected =
        (std::pow(p.run.touchdown_speed_mps, 2) - std::pow(p.run.stop_speed_mps, 2)) /
        (2.0 * p.runway.D * p.env.gravity_mps2);
    CHECK(stop_distance_lower_bound_m(p) == Approx(expected).epsilon(1e-12));
    p.run.hold_speed_time_s = 5.0;  // the test-bench drum resets v: no bound
    CHECK(stop_distance_lower_bound_m(p) == 0.0);
}

TEST_CASE("no landing stops short of the stop-distance bound, on any runway, with or without faults", "[bound]") {
    const Parameters nominal = paper_sim();
    const ControllerDesign design = design_controller(nominal);
    const IntegratorSettings settings = integrator_settings(nominal);
    LandingWorkspace workspace;
    for (const RunwayCondition& runway : runway_conditions())
        for (const double mass_kg : {4800.0, 5600.0, 6400.0})
            for (const bool sensor_fault : {false, true}) {
                RunSpec spec;
                spec.plant = nominal;
                spec.plant.aircraft.mass_kg = mass_kg;
                spec.plant.run.max_time_s = 600;
                spec.runway = std::string(runway.name);
                if (sensor_fault) {  // an over-reading ground speed: the controller asks for more slip
                    FaultSpec fault = default_fault(FaultKind::ground_speed_sensor);
                    fault.mode = 1;  // scale: v_m = v (1 + value)
                    REQUIRE(fault_info(FaultKind::ground_speed_sensor).modes[1].name == "scale");
                    fault.mode_value = 0.5;
                    spec.faults = {fault};
                }
                const double bound_m = stop_distance_lower_bound_m(prepare_plant(spec));
                const RunOutcome outcome = simulate_run(spec, design, settings, workspace);
                INFO(runway.name << ", " << mass_kg << " kg, sensor fault " << sensor_fault);
                REQUIRE(outcome.landing.stopped);
                CHECK(outcome.landing.stop_distance_m >= bound_m);
                // Not vacuous: fault-free, the anti-skid holds the friction near its peak.
                if (!sensor_fault) CHECK(bound_m > 0.7 * outcome.landing.stop_distance_m);
            }
}
