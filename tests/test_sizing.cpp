// The sizing method of docs/model.md §11 (paper Eqs. 1–4).

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "input_error.h"
#include "parameter_table.h"
#include "sizing.h"

using namespace isbs;

TEST_CASE("the reference parameter set satisfies the sizing method", "[sizing]") {
    const SizingResult r = size_isbs(default_parameters());
    CHECK(r.displacement_ok);
    CHECK(r.gas_volume_ok);
}

TEST_CASE("sizing areas match the uniform-deceleration geometry", "[sizing]") {
    const Parameters p = default_parameters();
    const SizingResult r = size_isbs(p);
    const double T = p.sizing.stop_time_s;
    const double Qf = p.sizing.brake_flow_m3ps + p.servo.pilot_leak_m3pspa * p.pump.set_pressure_pa;
    CHECK(r.required_flow_m3ps == Approx(Qf));

    // Area A (pump volume over the stop, a triangle) equals area B (need) at the minimum displacement.
    Parameters at_minimum = p;
    at_minimum.pump.displacement_m3prev = r.min_displacement_m3prev;
    const double area_a = 0.5 * size_isbs(at_minimum).initial_pump_flow_m3ps * T;
    CHECK(area_a == Approx(Qf * T));

    // Area C by numerical quadrature of max(0, Q_f − Q_s(t)).
    const double Qs0 = r.initial_pump_flow_m3ps;
    double area_c = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * T / n;
        area_c += std::max(0.0, Qf - Qs0 * (1 - t / T)) * T / n;
    }
    CHECK(r.deficit_volume_m3 == Approx(area_c).epsilon(1e-6));
    CHECK(Qs0 * (1 - r.deficit_start_time_s / T) == Approx(Qf));

    // The accumulator sized so delivers exactly area C between p_set and p_min.
    const double k = 1 / p.accumulator.polytropic_exponent;
    const double delivered = r.min_gas_volume_m3 * (std::pow(p.accumulator.precharge_pa / p.sizing.min_pressure_pa, k) -
                                                    std::pow(p.accumulator.precharge_pa / p.pump.set_pressure_pa, k));
    CHECK(delivered == Approx(r.deficit_volume_m3));
}

TEST_CASE("a pump or accumulator that is too small fails the sizing check", "[sizing]") {
    Parameters p = default_parameters();
    p.pump.displacement_m3prev = 0.1e-6;
    CHECK_FALSE(size_isbs(p).displacement_ok);
    p = default_parameters();
    p.accumulator.gas_volume_m3 = 0.01e-3;
    CHECK_FALSE(size_isbs(p).gas_volume_ok);
}

TEST_CASE("a precharge above the minimum pressure is rejected", "[sizing][errors]") {
    Parameters p = default_parameters();
    p.accumulator.precharge_pa = 7e6;
    CHECK_THROWS_AS(size_isbs(p), InputError);
}
