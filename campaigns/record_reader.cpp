#include "record_reader.h"

#include <cmath>

#include "engine.h"
#include "input_error.h"
#include "parameter_table.h"

namespace isbs {
namespace {

/// The first field of a decoded record that the campaign rules out, or "".
std::string misplaced_field(const Campaign& campaign, const Stratum& stratum, const RunRecord& r,
                            const SlotAddress& address) {
    if (r.run != address.run) return "run: " + std::to_string(r.run) + " in the slot of run " + std::to_string(address.run);
    if (r.stratum != address.stratum) return "stratum: another stratum's record";
    if (r.configuration != address.configuration) return "configuration: another configuration's record";
    if (campaign.mode != CampaignMode::importance && r.weight != 1.0) return "weight: not 1 outside importance mode";
    for (std::size_t i = 0; i < campaign.inputs.size(); ++i) {
        const CampaignInput& input = campaign.inputs[i];
        const double v = r.inputs[i];
        const bool valid = input.is_runway()
                               ? v == std::floor(v) && v >= 0 && v < static_cast<double>(input.distribution.names.size())
                               : v >= find_parameter(input.key)->min_value && v <= find_parameter(input.key)->max_value;
        if (!valid) return input.key + ": outside what the campaign draws";
    }
    for (std::size_t f = 0; f < campaign.faults.size(); ++f) {
        const FaultDraw& draw = r.faults[f];
        const auto modes = static_cast<int>(fault_info(campaign.faults[f].kind).modes.size());
        if (draw.mode >= modes || (modes > 0 && draw.mode < 0) || (modes == 0 && draw.mode != -1))
            return campaign.faults[f].name + ": not a mode of this fault";
        const bool forced = ((stratum.mask >> f) & 1U) != 0;
        if (!stratum.sampled_faults && draw.present != forced) return campaign.faults[f].name + ": presence against the stratum";
    }
    return "";
}

}  // namespace

bool read_slot(const Campaign& campaign, const std::vector<Stratum>& strata, const RecordCodec& codec,
               std::span<const double> slot, const SlotAddress& address, RunRecord& record) {
    std::string defect;
    const RecordCodec::Slot state = codec.decode(slot, record, &defect);
    if (state == RecordCodec::Slot::empty) return false;
    if (state == RecordCodec::Slot::finished)
        defect = misplaced_field(campaign, strata[static_cast<std::size_t>(address.stratum)], record, address);
    if (defect.empty() && !codec.checksum_matches(slot))
        defect = "checksum: does not match the record's bytes (a changed or flipped value)";
    if (!defect.empty())
        throw InputError({address.file, 0, ""},
                         "corrupted record (stratum " + strata[static_cast<std::size_t>(address.stratum)].label +
                             ", run " + std::to_string(address.run) + ", configuration " +
                             std::string(configuration_info(campaign.configurations[static_cast<std::size_t>(
                                 address.configuration)]).id) + "): " + defect);
    return true;
}

void for_each_record(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done,
                     const std::function<void(const RunRecord&)>& visit) {
    const RecordCodec codec(campaign.inputs.size(), campaign.faults.size());
    const std::vector<Stratum> all_strata = campaign_strata(campaign);
    const auto strata = static_cast<int>(all_strata.size());
    const auto configurations = campaign.configurations.size();
    std::vector<double> slots(codec.length() * configurations);
    // Stratified twins: the no-fault stratum (read first) in the same run and configuration.
    std::vector<TwinOutcome> no_fault_stratum;
    if (campaign.mode == CampaignMode::stratified)
        no_fault_stratum.resize(static_cast<std::size_t>(runs_done) * configurations);
    RunRecord record;
    for (int s = 0; s < strata; ++s) {
        for (long run = 0; run < runs_done; ++run) {
            checkpoint.read_many(record_slot(campaign, s, run, 0), configurations, slots);
            for (std::size_t c = 0; c < configurations; ++c) {
                const std::span<const double> slot(slots.data() + c * codec.length(), codec.length());
                if (!read_slot(campaign, all_strata, codec, slot, {checkpoint.path(), s, run, static_cast<int>(c)},
                               record))
                    throw InputError({checkpoint.path(), 0, ""}, "lacks run " + std::to_string(run) + " of stratum " +
                                                                     all_strata[static_cast<std::size_t>(s)].label);
                if (!no_fault_stratum.empty()) {
                    TwinOutcome& twin = no_fault_stratum[static_cast<std::size_t>(run) * configurations + c];
                    if (s == 0) twin = {TwinSource::no_fault_stratum, record.landing.status,
                                        record.landing.stop_distance_m, 0};
                    else if (record.twin.source == TwinSource::no_fault_stratum) record.twin = twin;
                }
                visit(record);
            }
        }
    }
}

}  // namespace isbs
