#include "cut_sets_csv.h"

#include "atomic_file.h"
#include "configurations.h"
#include "text.h"

namespace isbs {

void write_cut_sets_csv(std::ostream& out, const CampaignStatistics& statistics) {
    out << "configuration,rank,combination,probability,runs,attributable_overruns,conditional,conditional_low,"
           "conditional_high,contribution,upper_contribution,cumulative_share,minimal\n";
    for (const ConfigurationStatistics& c : statistics.configurations)
        for (long k = 0; k < c.cut_sets.cut_set_count; ++k) {
            const CutSet& cut = c.cut_sets.combinations[static_cast<std::size_t>(k)];
            out << configuration_info(c.configuration).id << ',' << k + 1 << ',' << cut.label << ','
                << shortest_text(cut.weight) << ',' << cut.trials << ',' << cut.events << ','
                << shortest_text(cut.conditional.probability) << ',' << shortest_text(cut.conditional.ci_low) << ','
                << shortest_text(cut.conditional.ci_high) << ',' << shortest_text(cut.contribution) << ','
                << shortest_text(cut.upper_contribution) << ',' << shortest_text(cut.cumulative_share) << ','
                << (cut.minimal ? "yes" : "no") << '\n';
        }
}

}  // namespace isbs
