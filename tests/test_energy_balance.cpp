// Energy balance of a full paper-sim landing: the kinetic energy lost equals the
// brake, drag, tyre-slip, rolling-resistance and pump work.

#include <catch2/catch.hpp>

#include "landing.h"
#include "scenario.h"

using namespace isbs;

namespace {

/// Trapezoidal work integrals of each power at the controller ticks.
class EnergyAudit : public TickObserver {
public:
    explicit EnergyAudit(const Parameters& p) : p_(p) {}

    void on_tick(const TickSample& s) override {
        const PlantOutputs o = plant_outputs(p_, s.state, s.inputs);
        const double v = s.state[kGroundSpeed], omega = s.state[kWheelSpeed];
        const double powers[kTerms] = {
            o.brake_torque_nm * omega,
            o.drag_force_n * v,
            o.friction_force_n * (v - omega * p_.wheel.radius_m),
            o.rolling_moment_nm * omega,
            p_.pump.gear_ratio * o.pump_shaft_torque_nm * omega,
        };
        if (ticks_ > 0)
            for (int i = 0; i < kTerms; ++i) work_j[i] += 0.5 * (last_[i] + powers[i]) * (s.time_s - last_time_s_);
        for (int i = 0; i < kTerms; ++i) last_[i] = powers[i];
        last_time_s_ = s.time_s;
        kinetic_j = 0.5 * p_.aircraft.mass_kg * v * v + 0.5 * p_.wheel.inertia_kgm2 * omega * omega;
        if (ticks_ == 0) initial_kinetic_j = kinetic_j;
        ++ticks_;
    }

    static constexpr int kTerms = 5;
    double work_j[kTerms] = {};
    double initial_kinetic_j = 0, kinetic_j = 0;

private:
    const Parameters& p_;
    double last_[kTerms] = {};
    double last_time_s_ = 0;
    long ticks_ = 0;
};

}  // namespace

TEST_CASE("paper-sim energy balance closes within 0.5 %", "[analytic][energy]") {
    const Parameters p = load_scenario("paper-sim").parameters;
    EnergyAudit audit(p);
    const LandingResult result = simulate_landing(p, &audit);
    REQUIRE(result.stopped);

    double work_j = 0;
    for (const double w : audit.work_j) {
        CHECK(w >= 0);
        work_j += w;
    }
    const double kinetic_lost_j = audit.initial_kinetic_j - audit.kinetic_j;
    CHECK(audit.initial_kinetic_j == Approx(17.9e6).epsilon(0.01));
    CHECK(work_j == Approx(kinetic_lost_j).epsilon(5e-3));
    // The brake takes the largest share; the pump recovers a small part (docs/model.md §12).
    for (int i = 1; i < EnergyAudit::kTerms; ++i) CHECK(audit.work_j[0] > audit.work_j[i]);
    CHECK(audit.work_j[4] < 1e-3 * kinetic_lost_j);
}
