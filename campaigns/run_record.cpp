#include "run_record.h"

#include <array>
#include <boost/crc.hpp>
#include <cstdint>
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
    ISBS_RESULT("integrator_steps", integrator.accepted_steps, finite),
    ResultField{"monitor_trip_time_s", [](const RunRecord& r) { return from_optional(r.monitor_trip_time_s); },
                [](RunRecord& r, double v) { r.monitor_trip_time_s = to_optional(v); },
                ResultField::Values::optional_finite},
};

#undef ISBS_RESULT
#undef ISBS_OPTIONAL_RESULT

constexpr std::size_t kHeadFields = 4;  // run, stratum, configuration, weight

/// CRC-32C (Castagnoli) of the fields' bytes.
std::uint32_t checksum(std::span<const double> fields) {
    boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;
    crc.process_bytes(fields.data(), fields.size_bytes());
    return crc.checksum();
}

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
      length_(kHeadFields + inputs + kPerFault * faults + kFields.size() + kTwinFields + kTrailer) {}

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
    slot[i] = static_cast<double>(checksum(slot.first(i)));
    slot[i + 1] = kFinishedMarker;
}

RecordCodec::Slot RecordCodec::decode(std::span<const double> slot, RunRecord& record, std::string* defect) const {
    if (slot[length_ - 1] != kFinishedMarker) return Slot::empty;
    const auto corrupt = [&](std::string_view field, std::string_view reason) {
        if (defect) *defect = std::string(field) + ": " + std::string(reason);
        return Slot::corrupt;
    };
    const auto integer_in = [](double v, double low, double high) { return v == std::floor(v) && v >= low && v <= high; };
    std::size_t i = 0;
    if (!integer_in(slot[0], 0, 9e15)) return corrupt("run", "not a run index");
    if (!integer_in(slot[1], 0, 1e9)) return corrupt("stratum", "not a stratum index");
    if (!integer_in(slot[2], 0, 1e3)) return corrupt("configuration", "not a configuration index");
    if (!(std::isfinite(slot[3]) && slot[3] > 0)) return corrupt("weight", "not a positive finite number");
    record.run = static_cast<long>(slot[i++]);
    record.stratum = static_cast<int>(slot[i++]);
    record.configuration = static_cast<int>(slot[i++]);
    record.weight = slot[i++];
    record.inputs.assign(slot.begin() + static_cast<std::ptrdiff_t>(i),
                         slot.begin() + static_cast<std::ptrdiff_t>(i + inputs_));
    for (std::size_t k = 0; k < inputs_; ++k)
        if (!std::isfinite(record.inputs[k])) return corrupt("input " + std::to_string(k + 1), "not finite");
    i += inputs_;
    record.faults.resize(faults_);
    for (std::size_t f = 0; f < faults_; ++f) {
        FaultDraw& draw = record.faults[f];
        const std::string name = "fault " + std::to_string(f + 1);
        if (slot[i] != 0.0 && slot[i] != 1.0) return corrupt(name, "presence is neither 0 nor 1");
        for (std::size_t k = 1; k < kPerFault; ++k)
            if (!std::isfinite(slot[i + k])) return corrupt(name, "a draw is not finite");
        if (!integer_in(slot[i + 4], -1, 1e3)) return corrupt(name, "not a sensor-mode index");
        draw.present = slot[i++] != 0.0;
        draw.onset_s = slot[i++];
        draw.severity[0] = slot[i++];
        draw.severity[1] = slot[i++];
        draw.mode = static_cast<int>(slot[i++]);
        draw.mode_value = slot[i++];
    }
    const bool failed = slot[i] == static_cast<double>(LandingStatus::numerical_failure);
    for (const ResultField& field : kFields) {
        const double v = slot[i++];
        bool valid = true;
        switch (field.values) {
            case ResultField::Values::finite: valid = std::isfinite(v) || (failed && std::isnan(v)); break;
            case ResultField::Values::optional_finite: valid = std::isfinite(v) || std::isnan(v); break;
            case ResultField::Values::flag: valid = v == 0.0 || v == 1.0; break;
            case ResultField::Values::status: valid = integer_in(v, 0, static_cast<double>(LandingStatus::overrun)); break;
        }
        if (!valid) return corrupt(field.name, "a value no run produces");
        field.set(record, v);
    }
    if (!integer_in(slot[i], 0, static_cast<double>(TwinSource::simulated))) return corrupt("twin", "not a twin source");
    if (!integer_in(slot[i + 1], 0, static_cast<double>(LandingStatus::overrun)))
        return corrupt("twin_status", "not a status");
    if (!integer_in(slot[i + 3], 0, 9e15)) return corrupt("twin_integrator_steps", "not a step count");
    record.twin.source = static_cast<TwinSource>(static_cast<int>(slot[i++]));
    record.twin.status = static_cast<LandingStatus>(static_cast<int>(slot[i++]));
    record.twin.stop_distance_m = slot[i++];
    record.twin.integrator_steps = static_cast<long>(slot[i++]);
    return Slot::finished;
}

bool RecordCodec::checksum_matches(std::span<const double> slot) const {
    const std::size_t fields = length_ - kTrailer;
    return slot[fields] == static_cast<double>(checksum(slot.first(fields)));
}

}  // namespace isbs
