#include "cut_sets_csv.h"

#include "atomic_file.h"
#include "configurations.h"

namespace isbs {

void write_cut_sets_csv(std::ostream& out, const CampaignStatistics& statistics) {
    out << "configuration,rank,combination,probability,runs,attributable_overruns,conditional,conditional_low,"
           "conditional_high,contribution,upper_contribution,cumulative_share,minimal\n";
    for (const ConfigurationStatistics& c : statistics.configurations)
        for (long k = 0; k < c.cut_sets.cut_set_count; ++k) {
            const CutSet& cut = c.cut_sets.combinations[static_cast<std::size_t>(k)];
            out << configuration_info(c.configuration).id << ',' << k + 1 << ',' << cut.label << ','
                << format_number(cut.weight) << ',' << cut.trials << ',' << cut.events << ','
                << format_number(cut.conditional.probability) << ',' << format_number(cut.conditional.ci_low) << ','
                << format_number(cut.conditional.ci_high) << ',' << format_number(cut.contribution) << ','
                << format_number(cut.upper_contribution) << ',' << format_number(cut.cumulative_share) << ','
                << (cut.minimal ? "yes" : "no") << '\n';
        }
}

}  // namespace isbs
