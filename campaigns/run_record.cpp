#include "run_record.h"

#include <array>
#include <cmath>
#include <limits>

namespace isbs {
namespace {

constexpr double kNull = std::numeric_limits<double>::quiet_NaN();

double from_optional(const std::optional<double>& value) { return value ? *value : kNull; }
std::optional<double> to_optional(double value) {
    return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

#define ISBS_RESULT(name, member, values)                                                      \
    ResultField {                                                                              \
        name, [](const RunRecord& r) { return static_cast<double>(r.landing.member); },       \
            [](RunRecord& r, double v) { r.landing.member = static_cast<decltype(r.landing.member)>(v); }, \
            ResultField::Values::values                                                        \
    }
#define ISBS_OPTIONAL_RESULT(name, member)                                                              \
    ResultField {                                                                                       \
        name, [](const RunRecord& r) { return from_optional(r.landing.member); },                      \
            [](RunRecord& r, double v) { r.landing.member = to_optional(v); },                         \
            ResultField::Values::optional_finite                                                        \
    }

const std::array kFields = {
    ResultField{"status", [](const RunRecord& r) { return static_cast<double>(r.landing.status); },
                [](RunRecord& r, double v) { r.landing.status = static_cast<LandingStatus>(static_cast<int>(v)); },
                ResultField::Values::status},
    ISBS_RESULT("stopped", stopped, flag),
    ISBS_RESULT("stop_time_s", stop_time_s, finite),
    ISBS_RESULT("stop_distance_m", stop_distance_m, finite),
    ISBS_OPTIONAL_RESULT("brake_start_time_s", brake_start_time_s),
    ISBS_OPTIONAL_RESULT("brake_time_s", brake_time_s),
    ISBS_OPTIONAL_RESULT("brake_distance_m", brake_distance_m),
    ISBS_RESULT("supply_pressure_peak_pa", supply_pressure_peak_pa, finite),
    ISBS_RESULT("supply_pressure_at_stop_pa", supply_pressure_at_stop_pa, finite),
    ISBS_OPTIONAL_RESULT("supply_pressure_min_braking_pa", supply_pressure_min_braking_pa),
    ISBS_OPTIONAL_RESULT("brake_pressure_median_pa", brake_pressure_median_pa),
    ISBS_RESULT("brake_pressure_max_pa", brake_pressure_max_pa, finite),
    ISBS_OPTIONAL_RESULT("brake_pressure_min_antiskid_pa", brake_pressure_min_antiskid_pa),
    ISBS_OPTIONAL_RESULT("slip_mean", slip_mean),
    ISBS_OPTIONAL_RESULT("slip_max", slip_max),
    ISBS_RESULT("wheel_lock_time_s", wheel_lock_time_s, finite),
    ISBS_RESULT("pump_torque_max_nm", pump_torque_max_nm, finite),
    ISBS_OPTIONAL_RESULT("accumulator_supply_speed_mps", accumulator_supply_speed_mps),
    ISBS_RESULT("pump_energy_j", pump_energy_j, finite),
    ISBS_RESULT("integrator_steps", integrator.accepted_steps, count),
    ResultField{"monitor_trip_time_s", [](const RunRecord& r) { return from_optional(r.monitor_trip_time_s); },
                [](RunRecord& r, double v) { r.monitor_trip_time_s = to_optional(v); },
                ResultField::Values::optional_finite},
};

#undef ISBS_RESULT
#undef ISBS_OPTIONAL_RESULT

}  // namespace

std::span<const ResultField> result_fields() { return kFields; }

std::string_view twin_source_name(TwinSource source) {
    switch (source) {
        case TwinSource::not_needed: return "not-needed";
        case TwinSource::self: return "self";
        case TwinSource::no_fault_stratum: return "no-fault-stratum";
        case TwinSource::simulated: return "simulated";
    }
    return "?";
}

}  // namespace isbs
