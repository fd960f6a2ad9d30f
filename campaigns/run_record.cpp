#include "run_record.h"

#include <array>
#include <cmath>
#include <limits>

namespace isbs {
namespace {

constexpr double kNull = std::numeric_limits<double>::quiet_NaN();
/// Written last into a slot: a slot without it was never finished.
constexpr double kFinishedMarker = 20261214.5;

double from_optional(const std::optional<double>& value) { return value ? *value : kNull; }
std::optional<double> to_optional(double value) {
    return std::isnan(value) ? std::nullopt : std::optional<double>(value);
}

#define ISBS_RESULT(name, member)                                                              \
    ResultField {                                                                              \
        name, [](const RunRecord& r) { return static_cast<double>(r.landing.member); },       \
            [](RunRecord& r, double v) { r.landing.member = static_cast<decltype(r.landing.member)>(v); } \
    }
#define ISBS_OPTIONAL_RESULT(name, member)                                                              \
    ResultField {                                                                                       \
        name, [](const RunRecord& r) { return from_optional(r.landing.member); },                      \
            [](RunRecord& r, double v) { r.landing.member = to_optional(v); }                          \
    }

const std::array kFields = {
    ResultField{"status", [](const RunRecord& r) { return static_cast<double>(r.landing.status); },
                [](RunRecord& r, double v) { r.landing.status = static_cast<LandingStatus>(static_cast<int>(v)); }},
    ISBS_RESULT("stopped", stopped),
    ISBS_RESULT("stop_time_s", stop_time_s),
    ISBS_RESULT("stop_distance_m", stop_distance_m),
    ISBS_OPTIONAL_RESULT("brake_start_time_s", brake_start_time_s),
    ISBS_OPTIONAL_RESULT("brake_time_s", brake_time_s),
    ISBS_OPTIONAL_RESULT("brake_distance_m", brake_distance_m),
    ISBS_RESULT("supply_pressure_peak_pa", supply_pressure_peak_pa),
    ISBS_RESULT("supply_pressure_at_stop_pa", supply_pressure_at_stop_pa),
    ISBS_OPTIONAL_RESULT("supply_pressure_min_braking_pa", supply_pressure_min_braking_pa),
    ISBS_OPTIONAL_RESULT("brake_pressure_median_pa", brake_pressure_median_pa),
    ISBS_RESULT("brake_pressure_max_pa", brake_pressure_max_pa),
    ISBS_OPTIONAL_RESULT("brake_pressure_min_antiskid_pa", brake_pressure_min_antiskid_pa),
    ISBS_OPTIONAL_RESULT("slip_mean", slip_mean),
    ISBS_OPTIONAL_RESULT("slip_max", slip_max),
    ISBS_RESULT("wheel_lock_time_s", wheel_lock_time_s),
    ISBS_RESULT("pump_torque_max_nm", pump_torque_max_nm),
    ISBS_OPTIONAL_RESULT("accumulator_supply_speed_mps", accumulator_supply_speed_mps),
    ISBS_RESULT("pump_energy_j", pump_energy_j),
    ISBS_RESULT("integrator_steps", integrator.accepted_steps),
    ResultField{"monitor_trip_time_s", [](const RunRecord& r) { return from_optional(r.monitor_trip_time_s); },
                [](RunRecord& r, double v) { r.monitor_trip_time_s = to_optional(v); }},
};

#undef ISBS_RESULT
#undef ISBS_OPTIONAL_RESULT

constexpr std::size_t kHeadFields = 4;  // run, stratum, configuration, weight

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

RecordCodec::RecordCodec(std::size_t inputs, std::size_t faults)
    : inputs_(inputs),
      faults_(faults),
      length_(kHeadFields + inputs + kPerFault * faults + kFields.size() + kTwinFields + 1) {}

void RecordCodec::encode(const RunRecord& record, std::span<double> slot) const {
    std::size_t i = 0;
    slot[i++] = static_cast<double>(record.run);
    slot[i++] = record.stratum;
    slot[i++] = record.configuration;
    slot[i++] = record.weight;
    for (std::size_t k = 0; k < inputs_; ++k) slot[i++] = record.inputs[k];
    for (std::size_t f = 0; f < faults_; ++f) {
        const FaultDraw& draw = record.faults[f];
        slot[i++] = draw.present ? 1.0 : 0.0;
        slot[i++] = draw.onset_s;
        slot[i++] = draw.severity[0];
        slot[i++] = draw.severity[1];
        slot[i++] = draw.mode;
        slot[i++] = draw.mode_value;
    }
    for (const ResultField& field : kFields) slot[i++] = field.get(record);
    slot[i++] = static_cast<double>(record.twin.source);
    slot[i++] = static_cast<double>(record.twin.status);
    slot[i++] = record.twin.stop_distance_m;
    slot[i++] = static_cast<double>(record.twin.integrator_steps);
    slot[i] = kFinishedMarker;
}

bool RecordCodec::decode(std::span<const double> slot, RunRecord& record) const {
    if (slot[length_ - 1] != kFinishedMarker) return false;
    std::size_t i = 0;
    record.run = static_cast<long>(slot[i++]);
    record.stratum = static_cast<int>(slot[i++]);
    record.configuration = static_cast<int>(slot[i++]);
    record.weight = slot[i++];
    record.inputs.assign(slot.begin() + static_cast<std::ptrdiff_t>(i),
                         slot.begin() + static_cast<std::ptrdiff_t>(i + inputs_));
    i += inputs_;
    record.faults.resize(faults_);
    for (std::size_t f = 0; f < faults_; ++f) {
        FaultDraw& draw = record.faults[f];
        draw.present = slot[i++] != 0.0;
        draw.onset_s = slot[i++];
        draw.severity[0] = slot[i++];
        draw.severity[1] = slot[i++];
        draw.mode = static_cast<int>(slot[i++]);
        draw.mode_value = slot[i++];
    }
    for (const ResultField& field : kFields) field.set(record, slot[i++]);
    record.twin.source = static_cast<TwinSource>(static_cast<int>(slot[i++]));
    record.twin.status = static_cast<LandingStatus>(static_cast<int>(slot[i++]));
    record.twin.stop_distance_m = slot[i++];
    record.twin.integrator_steps = static_cast<long>(slot[i++]);
    return true;
}

}  // namespace isbs
