#include "subset_report.h"

#include <cmath>

#include "configurations.h"
#include "html_text.h"
#include "subset_statistics.h"
#include "text.h"

namespace isbs {
namespace {


void write_levels(std::ostream& out, const SubsetEstimate& e) {
    out << "<table><tr><th>level ℓ</th><th>threshold b<sub>ℓ</sub> (m)</th><th>conditional probability "
           "p̂<sub>ℓ</sub></th><th>its CoV δ<sub>ℓ</sub></th><th>P̂(stop distance ≥ b<sub>ℓ</sub>)</th></tr>\n";
    double cumulative = 1.0;
    for (std::size_t level = 0; level < e.level_probabilities.size(); ++level) {
        cumulative *= e.level_probabilities[level];
        out << "<tr><td class=n>" << level << "</td><td class=n>" << html_number(e.thresholds[level]) << "</td><td class=n>"
            << html_number(e.level_probabilities[level]) << "</td><td class=n>" << html_number(e.level_covs[level])
            << "</td><td class=n>" << html_number(cumulative) << "</td></tr>\n";
    }
    out << "</table>\n";
}

}  // namespace

void write_subset_section(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics) {
    out << "<h2 id=subset>Subset simulation</h2>\n<p>P(stop distance &gt; " << html_number(campaign.runway_length_m)
        << " m, no fault) by subset simulation (Au &amp; Beck 2001): every uncertain input is one standard normal "
           "dimension, taken to its distribution by its quantile function; levels of "
        << campaign.settings<SubsetSettings>().samples_per_level << " landings each, thresholds at conditional probability "
        << html_number(campaign.settings<SubsetSettings>().level_probability)
        << ", component-wise modified Metropolis chains; landings that do not stop count as exceeding.</p>\n"
           "<p><b>P̂ is an estimate with an estimated coefficient of variation, not a confidence bound.</b> The CoV "
           "formula δ = √(Σ δ<sub>ℓ</sub>²) neglects the correlation between levels, so it is a lower bound on the "
           "true CoV, and it is known to understate the spread at small P. A criterion compares P̂ (1 ± "
        << html_number(kSubsetCovMargin) << " δ) with its limit.</p>\n";
    for (const ConfigurationStatistics& c : statistics.configurations) {
        const SubsetEstimate& e = *c.subset;
        const double plain = plain_sampling_landings(e.probability, e.cov);
        out << "<h3>" << configuration_info(c.configuration).id << "</h3>\n<table>"
            << "<tr><th>estimate P̂</th><td class=n>" << html_number(e.probability) << "</td></tr>"
            << "<tr><th>coefficient of variation δ</th><td class=n>" << html_number(e.cov) << "</td></tr>"
            << "<tr><th>landings</th><td class=n>" << e.evaluations << "</td></tr>"
            << "<tr><th>levels</th><td class=n>" << e.level_probabilities.size()
            << (e.finished ? "" : " (unfinished: max_levels reached before the runway length)") << "</td></tr>"
            << "<tr><th>numerical failures (counted as exceeding)</th><td class=n>" << c.numerical_failures
            << "</td></tr><tr><th>plain Monte Carlo for the same δ, n = (1 − P̂)/(P̂ δ²)</th><td class=n>"
            << html_number(plain) << " landings (" << html_number(plain / static_cast<double>(e.evaluations))
            << " × these)</td></tr></table>\n";
        write_levels(out, e);
    }
}

}  // namespace isbs
