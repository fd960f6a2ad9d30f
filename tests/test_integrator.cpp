// The Rosenbrock integrator converges at its stated order on a problem with a
// known solution, keeps ROS2's order with a stale Jacobian (W-method), and
// reports failure instead of returning garbage.

#include <catch2/catch.hpp>

#include <cmath>

#include "rosenbrock.h"

using namespace isbs;

namespace {

/// An autonomous 7-state problem with a known solution from y(0) = (0, 1, 0, 1, 0, 0, 0):
/// t' = 1; u' = −u² (u = 1/(1+t)); Prothero–Robinson w' = λ(w − sin t) + cos t (w = sin t);
/// harmonic pair c' = s, s' = −c (c = cos t, s = −sin t); two idle states.
State test_rates(const State& y) {
    constexpr double lambda = -20.0;
    State r = State::Zero();
    r[0] = 1.0;
    r[1] = -y[1] * y[1];
    r[2] = lambda * (y[2] - std::sin(y[0])) + std::cos(y[0]);
    r[3] = y[4];
    r[4] = -y[3];
    return r;
}

State exact(double t) {
    State y = State::Zero();
    y << t, 1.0 / (1.0 + t), std::sin(t), std::cos(t), -std::sin(t), 0, 0;
    return y;
}

/// Max-norm error at t = 1 with n equal steps (tolerances so loose that no step is rejected).
double error_with_steps(const RosenbrockTableau& method, int jacobian_max_age, int n) {
    IntegratorSettings settings;
    settings.method = &method;
    settings.rtol = 1e12;
    settings.atol_fraction = 1e12;
    settings.jacobian_max_age = jacobian_max_age;
    RosenbrockIntegrator integrator(settings, State::Ones());
    State y = exact(0.0);
    for (int i = 0; i < n; ++i) REQUIRE(integrator.advance(test_rates, y, 1.0 / n));
    REQUIRE(integrator.stats().accepted_steps == n);
    return (y - exact(1.0)).cwiseAbs().maxCoeff();
}

double observed_order(const RosenbrockTableau& method, int jacobian_max_age, int steps) {
    const double coarse = error_with_steps(method, jacobian_max_age, steps);
    const double fine = error_with_steps(method, jacobian_max_age, 2 * steps);
    return std::log2(coarse / fine);
}

}  // namespace

TEST_CASE("ROS2 converges at order 2 with a fresh Jacobian every step", "[integrator]") {
    CHECK(observed_order(kRos2, 1, 40) == Approx(2.0).margin(0.1));
}

TEST_CASE("ROS2 keeps order 2 with a Jacobian that is never refreshed (W-method)", "[integrator]") {
    // The frozen Jacobian is far off for the stiff Prothero–Robinson component, so
    // the asymptotic order shows at smaller steps than with a fresh one.
    CHECK(observed_order(kRos2, 1000000, 640) == Approx(2.0).margin(0.1));
}

TEST_CASE("ROS3P converges at order 3 with the exact Jacobian", "[integrator]") {
    CHECK(observed_order(kRos3p, 1, 40) == Approx(3.0).margin(0.1));
}

TEST_CASE("adaptive steps meet the tolerance on the test problem", "[integrator]") {
    for (const double rtol : {1e-4, 1e-7}) {
        IntegratorSettings settings;
        settings.rtol = rtol;
        settings.atol_fraction = rtol;
        RosenbrockIntegrator integrator(settings, State::Ones());
        State y = exact(0.0);
        REQUIRE(integrator.advance(test_rates, y, 1.0));
        CHECK((y - exact(1.0)).cwiseAbs().maxCoeff() < 100 * rtol);
    }
}

TEST_CASE("a right-hand side that turns non-finite makes advance fail", "[integrator]") {
    RosenbrockIntegrator integrator(IntegratorSettings{}, State::Ones());
    State y = State::Ones();
    const auto blows_up = [](const State& s) {
        State r = State::Zero();
        r[0] = 1.0 / (1.0 - s[0]);  // singular at y0 = 1, which y starts on
        return r;
    };
    CHECK_FALSE(integrator.advance(blows_up, y, 1.0));
}
