#include "record_codec.h"

#include <boost/crc.hpp>
#include <cmath>
#include <cstdint>

namespace isbs {
namespace {

/// Written last into a slot: a slot without it was never finished.
constexpr double kFinishedMarker = 20261214.5;
constexpr std::size_t kHeadFields = 4;   // run, stratum, configuration, weight
constexpr std::size_t kPerFault = 6;     // presence, onset, two severities, mode, mode value
constexpr std::size_t kTwinFields = 4;   // source, status, stop distance, integrator steps
constexpr std::size_t kTrailer = 2;      // checksum, marker

}  // namespace

RecordCodec::RecordCodec(const Campaign& campaign)
    : inputs_(campaign.inputs.size()),
      faults_(campaign.faults.size()),
      length_(kHeadFields + inputs_ + kPerFault * faults_ + result_fields().size() + kTwinFields + kTrailer),
      campaign_hash_(campaign.file_hash),
      layout_(campaign) {}

double RecordCodec::seal(std::span<const double> slot, std::size_t index) const {
    boost::crc_optimal<32, 0x1EDC6F41, 0xFFFFFFFF, 0xFFFFFFFF, true, true> crc;  // CRC-32C (Castagnoli)
    crc.process_bytes(campaign_hash_.data(), campaign_hash_.size());
    unsigned char index_bytes[8];
    for (int i = 0; i < 8; ++i) index_bytes[i] = static_cast<unsigned char>(static_cast<std::uint64_t>(index) >> (8 * i));
    crc.process_bytes(index_bytes, sizeof index_bytes);
    crc.process_bytes(slot.data(), (length_ - kTrailer) * sizeof(double));
    return static_cast<double>(crc.checksum());
}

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
    for (const ResultField& field : result_fields()) slot[i++] = field.get(record);
    slot[i++] = static_cast<double>(record.twin.source);
    slot[i++] = static_cast<double>(record.twin.status);
    slot[i++] = record.twin.stop_distance_m;
    slot[i++] = static_cast<double>(record.twin.integrator_steps);
    slot[i] = seal(slot, layout_.slot(record.stratum, record.run, record.configuration));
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
    for (const ResultField& field : result_fields()) {
        const double v = slot[i++];
        bool valid = true;
        switch (field.values) {
            case ResultField::Values::finite: valid = std::isfinite(v) || (failed && std::isnan(v)); break;
            case ResultField::Values::optional_finite: valid = std::isfinite(v) || std::isnan(v); break;
            case ResultField::Values::flag: valid = v == 0.0 || v == 1.0; break;
            case ResultField::Values::status: valid = integer_in(v, 0, static_cast<double>(LandingStatus::overrun)); break;
            case ResultField::Values::count: valid = integer_in(v, 0, 9e15); break;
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

bool RecordCodec::sealed_for(std::span<const double> slot, std::size_t index) const {
    return slot[length_ - kTrailer] == seal(slot, index);
}

}  // namespace isbs
