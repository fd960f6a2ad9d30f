#include "record_reader.h"

#include <stdexcept>

#include "engine.h"
#include "strata.h"

namespace isbs {

void for_each_record(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done,
                     const std::function<void(const RunRecord&)>& visit) {
    const RecordCodec codec(campaign.inputs.size(), campaign.faults.size());
    const auto strata = static_cast<int>(campaign_strata(campaign).size());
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
                if (!codec.decode(slot, record))
                    throw std::runtime_error("checkpoint " + checkpoint.path() + " lacks run " + std::to_string(run) +
                                             " of stratum " + std::to_string(s));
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
