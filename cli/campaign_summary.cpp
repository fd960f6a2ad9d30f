#include "campaign_summary.h"

#include <iostream>

#include "configurations.h"
#include "text.h"

namespace isbs::cli {
namespace {

void print_configurations(const CampaignStatistics& s) {
    for (const auto& c : s.configurations) {
        std::cout << configuration_info(c.configuration).id << ": ";
        if (c.subset)
            std::cout << c.runs << " landings, " << c.subset->level_probabilities.size()
                      << " levels, P(overrun, no fault) estimate " << c.subset->probability << " (CoV "
                      << c.subset->cov << (c.subset->finished ? "" : ", unfinished at max_levels") << "), ";
        else
            std::cout << c.runs << " runs, P(overrun) " << c.overrun.probability << " [" << c.overrun.ci_low << ", "
                      << c.overrun.ci_high << "], stop p99 " << c.stop_distance_m.p99 << " m, ";
        std::cout << c.numerical_failures << " numerical failures\n";
    }
}

void print_summary(const Campaign& campaign, const CampaignStatistics& s, const std::string& out) {
    print_configurations(s);
    for (const auto& r : s.criteria)
        std::cout << (r.holds ? "PASS " : "FAIL ") << r.criterion->name << " ["
                  << configuration_info(r.configuration).id << "]: " << r.criterion->metric.name << " = "
                  << (r.undefined.empty() ? shortest_text(r.value) : r.undefined)
                  << (r.cov ? " (estimate, CoV " + shortest_text(*r.cov) + ")" : "")
                  << (r.bound ? " (bound " + shortest_text(*r.bound) + ")" : "")
                  << (r.criterion->max ? " <= " + shortest_text(*r.criterion->max) : "")
                  << (r.criterion->min ? " >= " + shortest_text(*r.criterion->min) : "") << '\n';
    std::cout << "campaign " << campaign.name << ": " << (s.all_criteria_hold ? "all criteria hold" : "CRITERIA FAIL")
              << "; report: " << out << "/report.html\n";
}

}  // namespace

int print_campaign_summary(const Campaign& campaign, const CampaignStatistics& statistics, const std::string& out) {
    print_summary(campaign, statistics, out);
    return statistics.all_criteria_hold ? 0 : 1;
}

}  // namespace isbs::cli
