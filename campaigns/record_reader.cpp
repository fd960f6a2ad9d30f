#include "record_reader.h"

#include <cmath>

#include "input_error.h"
#include "parameter_table.h"

namespace isbs {
RecordChecker::RecordChecker(const Campaign& campaign)
    : campaign_(campaign),
      strata_(campaign_strata(campaign)),
      codec_(campaign) {
    for (const CampaignInput& input : campaign.inputs) {
        if (input.is_runway()) {
            input_ranges_.emplace_back(0.0, static_cast<double>(input.runway_conditions().names.size()) - 1.0);
        } else {
            const ParameterInfo* info = find_parameter(input.key);
            input_ranges_.emplace_back(info->min_value, info->max_value);
        }
    }
}

std::string RecordChecker::misplaced_field(const RunRecord& r, const SlotAddress& address) const {
    if (r.run != address.run) return "run: " + std::to_string(r.run) + " in the slot of run " + std::to_string(address.run);
    if (r.stratum != address.stratum) return "stratum: another stratum's record";
    if (r.configuration != address.configuration) return "configuration: another configuration's record";
    if (!campaign_.in_mode<ImportanceSettings>() && r.weight != 1.0) return "weight: not 1 outside importance mode";
    for (std::size_t i = 0; i < campaign_.inputs.size(); ++i) {
        const double v = r.inputs[i];
        const auto [low, high] = input_ranges_[i];
        const bool whole = !campaign_.inputs[i].is_runway() || v == std::floor(v);
        if (!(whole && v >= low && v <= high)) return campaign_.inputs[i].key + ": outside what the campaign draws";
    }
    const Stratum& stratum = strata_[static_cast<std::size_t>(address.stratum)];
    for (std::size_t f = 0; f < campaign_.faults.size(); ++f) {
        const FaultDraw& draw = r.faults[f];
        const auto modes = static_cast<int>(fault_info(campaign_.faults[f].kind).modes.size());
        if (draw.mode >= modes || (modes > 0 && draw.mode < 0) || (modes == 0 && draw.mode != -1))
            return campaign_.faults[f].name + ": not a mode of this fault";
        const bool forced = ((stratum.mask >> f) & 1U) != 0;
        if (!stratum.sampled_faults && draw.present != forced)
            return campaign_.faults[f].name + ": presence against the stratum";
    }
    return "";
}

bool RecordChecker::read(std::span<const double> slot, const SlotAddress& address, RunRecord& record) const {
    std::string defect;
    const RecordCodec::Slot state = codec_.decode(slot, record, &defect);
    if (state == RecordCodec::Slot::empty) return false;
    if (state == RecordCodec::Slot::finished) defect = misplaced_field(record, address);
    if (defect.empty() && !codec_.sealed_for(slot, layout().slot(address.stratum, address.run, address.configuration)))
        defect = "checksum: not this campaign's record for this slot (it belongs to another campaign or slot, or a "
                 "value was changed or flipped)";
    if (!defect.empty())
        throw InputError({address.file, 0, ""},
                         "corrupted record (stratum " + strata_[static_cast<std::size_t>(address.stratum)].label +
                             ", run " + std::to_string(address.run) + ", configuration " +
                             std::string(configuration_info(campaign_.configurations[static_cast<std::size_t>(
                                 address.configuration)]).id) + "): " + defect);
    return true;
}

void for_each_record(const Campaign& campaign, const RecordStore& store, long units_begin, long units_end,
                     const std::function<void(const RunRecord&)>& visit) {
    const RecordChecker checker(campaign);
    const RecordCodec& codec = checker.codec();
    const RecordLayout& layout = checker.layout();
    const std::vector<Stratum>& all_strata = checker.strata();
    const auto strata = static_cast<int>(all_strata.size());
    const auto configurations = campaign.configurations.size();
    std::vector<double> slots(codec.length() * configurations);
    RunRecord record;
    const auto read = [&](const std::vector<double>& from, int s, long run, std::size_t c, RunRecord& into) {
        const std::span<const double> slot(from.data() + c * codec.length(), codec.length());
        if (!checker.read(slot, {store.name(), s, run, static_cast<int>(c)}, into))
            throw InputError({store.name(), 0, ""}, "lacks run " + std::to_string(run) + " of stratum " +
                                                     all_strata[static_cast<std::size_t>(s)].label);
    };
    // Stratified twins: the no-fault stratum's landing in the same run and configuration,
    // kept for the range's own no-fault runs (read first) and read where a run lies before them.
    const bool stratified = campaign.in_mode<StratifiedSettings>();
    const long first_no_fault = layout.runs_within(0, units_begin);
    std::vector<TwinOutcome> no_fault_stratum;
    if (stratified)
        no_fault_stratum.resize(static_cast<std::size_t>(layout.runs_within(0, units_end) - first_no_fault) *
                                configurations);
    RunRecord earlier;
    std::vector<double> earlier_slots(slots.size());
    const auto twin_of = [&](long run, std::size_t c) {
        if (run >= first_no_fault) return no_fault_stratum[static_cast<std::size_t>(run - first_no_fault) * configurations + c];
        store.read_many(layout.slot(0, run, 0), configurations, earlier_slots);
        read(earlier_slots, 0, run, c, earlier);
        return TwinOutcome{TwinSource::no_fault_stratum, earlier.landing.status, earlier.landing.stop_distance_m, 0};
    };
    for (int s = 0; s < strata; ++s) {
        for (long run = layout.runs_within(s, units_begin); run < layout.runs_within(s, units_end); ++run) {
            store.read_many(layout.slot(s, run, 0), configurations, slots);
            for (std::size_t c = 0; c < configurations; ++c) {
                read(slots, s, run, c, record);
                if (stratified && s == 0)
                    no_fault_stratum[static_cast<std::size_t>(run - first_no_fault) * configurations + c] = {
                        TwinSource::no_fault_stratum, record.landing.status, record.landing.stop_distance_m, 0};
                else if (stratified && record.twin.source == TwinSource::no_fault_stratum)
                    record.twin = twin_of(run, c);
                visit(record);
            }
        }
    }
}

void for_each_record(const Campaign& campaign, const RecordStore& store, long units_done,
                     const std::function<void(const RunRecord&)>& visit) {
    for_each_record(campaign, store, 0, units_done, visit);
}

}  // namespace isbs
