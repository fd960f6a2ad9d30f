// Fault specs ID[:key=value[,key=value]][@ONSET_S]: what they parse to, and a clear
// error naming the culprit and the valid choices for every kind of bad one.

#include <catch2/catch.hpp>

#include "configurations.h"
#include "fault_spec.h"
#include "input_error.h"
#include "runway_conditions.h"

using namespace isbs;

namespace {
std::string error_of(const std::string& spec) {
    try {
        parse_fault_spec(spec);
    } catch (const InputError& error) {
        return error.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("fault specs parse ids, severities, sensor modes and onsets", "[faults][spec]") {
    const FaultSpec shear = parse_fault_spec("pump-shaft-shear@15");
    CHECK(shear.kind == FaultKind::pump_shaft_shear);
    CHECK(shear.onset_s == 15.0);
    CHECK(shear.text == "pump-shaft-shear@15");

    const FaultSpec leak = parse_fault_spec("servo-leakage:k=10@20");
    CHECK(leak.severity[0] == 10.0);
    CHECK(leak.onset_s == 20.0);
    CHECK(parse_fault_spec("servo-leakage").severity[0] == 5.0);  // the catalogue default

    const FaultSpec gas = parse_fault_spec("accumulator-precharge-loss:f=0.8");
    CHECK(gas.severity[0] == 0.8);
    CHECK(gas.onset_s == 0.0);

    const FaultSpec wheel = parse_fault_spec("wheel-speed-sensor:mode=bias,value=3@10");
    CHECK(wheel.info().modes[static_cast<std::size_t>(wheel.mode)].name == "bias");
    CHECK(wheel.mode_value == 3.0);
    CHECK(wheel.onset_s == 10.0);
    const FaultSpec ground = parse_fault_spec("ground-speed-sensor:mode=scale,value=0.05");
    CHECK(ground.info().modes[static_cast<std::size_t>(ground.mode)].name == "scale");
    CHECK(parse_fault_spec("relief-stuck-open@12").severity[0] == 1e-12);
    CHECK(parse_fault_spec("pump-wear:d=0.6").severity[0] == 0.6);
    CHECK(parse_fault_spec("wheel-speed-sensor:mode=stuck@10").mode == 2);
    for (const char* id : {"shutoff-stuck-closed", "central-hydraulic-loss", "backup-motor-fail"})
        CHECK(parse_fault_spec(id).onset_s == 0.0);
}

TEST_CASE("an unknown fault id lists the catalogue", "[faults][spec][errors]") {
    CHECK(error_of("pump-shear@10") ==
          "--fault pump-shear@10: unknown fault 'pump-shear' (faults: pump-shaft-shear, pump-wear, servo-leakage, "
          "accumulator-precharge-loss, relief-stuck-open, shutoff-stuck-closed, wheel-speed-sensor, "
          "ground-speed-sensor, central-hydraulic-loss, backup-motor-fail)");
}

TEST_CASE("bad fault parameters name the parameter and the valid ones", "[faults][spec][errors]") {
    CHECK(error_of("servo-leakage:q=3") ==
          "--fault servo-leakage:q=3: servo-leakage: has no parameter 'q' (parameters: k)");
    CHECK(error_of("pump-shaft-shear:k=3") ==
          "--fault pump-shaft-shear:k=3: pump-shaft-shear: has no parameter 'k' (parameters: none)");
    CHECK(error_of("servo-leakage:k") == "--fault servo-leakage:k: servo-leakage: expected key=value, got 'k'");
    CHECK(error_of("servo-leakage:k=big") == "--fault servo-leakage:k=big: 'big' is not a number");
}

TEST_CASE("severities out of range name the range", "[faults][spec][errors]") {
    CHECK(error_of("servo-leakage:k=0.5") ==
          "--fault servo-leakage:k=0.5: servo-leakage: k = 0.5 out of range: allowed range [1, 10000]");
    CHECK(error_of("pump-wear:d=1") == "--fault pump-wear:d=1: pump-wear: d = 1 out of range: allowed range [0, 0.999]");
    CHECK(error_of("accumulator-precharge-loss:f=1.5") ==
          "--fault accumulator-precharge-loss:f=1.5: accumulator-precharge-loss: f = 1.5 out of range: allowed range "
          "[0, 1]");
    CHECK(error_of("wheel-speed-sensor:mode=scale,value=20") ==
          "--fault wheel-speed-sensor:mode=scale,value=20: wheel-speed-sensor: value = 20 out of range: allowed range "
          "[-1, 10]");
    CHECK(error_of("ground-speed-sensor:mode=bias,value=-500") ==
          "--fault ground-speed-sensor:mode=bias,value=-500: ground-speed-sensor: value = -500 out of range: allowed "
          "range [-100, 100] m/s");
}

TEST_CASE("sensor modes: required, known, and only the valued ones take a value", "[faults][spec][errors]") {
    CHECK(error_of("wheel-speed-sensor@3") ==
          "--fault wheel-speed-sensor@3: wheel-speed-sensor: needs mode=... (modes: bias, scale, stuck, dropout)");
    CHECK(error_of("ground-speed-sensor:mode=stuck") ==
          "--fault ground-speed-sensor:mode=stuck: ground-speed-sensor: unknown mode 'stuck' (modes: bias, scale)");
    CHECK(error_of("wheel-speed-sensor:mode=dropout,value=2") ==
          "--fault wheel-speed-sensor:mode=dropout,value=2: wheel-speed-sensor: mode=dropout takes no value");
}

TEST_CASE("onsets: latent faults reject one, others need a number from 0 on", "[faults][spec][errors]") {
    CHECK(error_of("pump-wear:d=0.2@5") ==
          "--fault pump-wear:d=0.2@5: pump-wear: is latent (present from touchdown) and takes no onset");
    CHECK(error_of("accumulator-precharge-loss@0") ==
          "--fault accumulator-precharge-loss@0: accumulator-precharge-loss: is latent (present from touchdown) and "
          "takes no onset");
    CHECK(error_of("pump-shaft-shear@soon") == "--fault pump-shaft-shear@soon: 'soon' is not a number");
    CHECK(error_of("pump-shaft-shear@") == "--fault pump-shaft-shear@: '' is not a number");
    CHECK(error_of("pump-shaft-shear@-1") ==
          "--fault pump-shaft-shear@-1: pump-shaft-shear: onset -1 s out of range: allowed range [0, 1e6] s");
}

TEST_CASE("unknown runway conditions and configurations list the valid ones", "[faults][errors]") {
    CHECK_THROWS_WITH(require_runway_condition("slushy", "--runway"),
                      "--runway: unknown runway condition 'slushy' (conditions: dry, wet, snow, icy)");
    CHECK_THROWS_WITH(require_configuration("isbs+battery", "--config"),
                      "--config: unknown configuration 'isbs+battery' (configurations: isbs, isbs+aux-motor, "
                      "isbs+backup-motor, isbs+central)");
}
