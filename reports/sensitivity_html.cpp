#include "sensitivity_html.h"

#include <algorithm>
#include <numeric>

#include "configurations.h"
#include "html_text.h"
#include "sample_design.h"
#include "svg_plot.h"
#include "text.h"

namespace isbs {
namespace {

/// The inputs in order of decreasing total index (NaN last), at most `count`.
std::vector<std::size_t> leading_inputs(const OutputSensitivity& o, std::size_t count) {
    std::vector<std::size_t> order(o.indices.size());
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](std::size_t i) { return std::isnan(o.indices[i].total) ? -1.0 : o.indices[i].total; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) > key(b); });
    order.resize(std::min(count, order.size()));
    return order;
}

void write_output(std::ostream& out, const OutputSensitivity& o, const std::vector<std::string>& inputs,
                  const std::string& configuration) {
    out << "<h3>" << configuration << ": <code>" << o.output << "</code></h3>\n";
    if (!o.undefined.empty()) {
        out << "<p>No indices: " << xml_escape(o.undefined) << ".</p>\n";
        return;
    }
    out << "<p>Variance " << html_number(o.variance) << "; most of it is explained by";
    const std::vector<std::size_t> leading = leading_inputs(o, 3);
    for (std::size_t k = 0; k < leading.size(); ++k)
        out << (k == 0 ? " " : k + 1 == leading.size() ? " and " : ", ") << "<code>" << xml_escape(inputs[leading[k]])
            << "</code> (total " << html_number(o.indices[leading[k]].total, 2) << ")";
    out << ".</p>\n<table><tr><th>input</th><th>first order S<sub>i</sub></th><th>total S<sub>Ti</sub></th></tr>";
    for (std::size_t i = 0; i < o.indices.size(); ++i) {
        const SobolIndexEstimate& e = o.indices[i];
        out << "<tr><td><code>" << xml_escape(inputs[i]) << "</code></td><td class=n>" << html_interval(e.first, e.first_ci)
            << "</td><td class=n>" << html_interval(e.total, e.total_ci) << "</td></tr>";
    }
    out << "</table>\n";
    Series first{"first order", {}, {}}, total{"total", {}, {}};
    for (const SobolIndexEstimate& e : o.indices) {
        first.y.push_back(e.first);
        total.y.push_back(e.total);
    }
    out << "<div class=plots>"
        << bar_chart({"Sobol' indices of " + o.output + ", " + configuration, {"input"}, {"index", false, 0.0, std::nullopt},
                      std::max(640.0, 110.0 * static_cast<double>(inputs.size()))},
                     inputs, {first, total})
        << "</div>\n";
}

}  // namespace

void write_sensitivity_section(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics) {
    const std::vector<std::string> inputs = uncertain_draw_labels(campaign);
    const SensitivitySettings& design = campaign.settings<SensitivitySettings>();
    out << "<h2 id=sensitivity>Sensitivity: Sobol' indices</h2>\n<p>A pick-freeze design of N = "
        << design.base_samples << " base rows over the d = " << inputs.size() << " uncertain inputs, N (d + 2) = "
        << campaign.runs << " landings per configuration. The first-order index S<sub>i</sub> is the share of the "
           "output's variance that x<sub>i</sub> explains alone (Martinez's estimator: the correlation of f(B) and "
           "f(A<sub>B</sub><sup>(i)</sup>)); the total index S<sub>Ti</sub> adds every interaction of x<sub>i</sub> "
           "(Jansen's estimator). Intervals: "
        << html_number(campaign.confidence * 100, 3) << " % percentile bootstrap over the base rows ("
        << design.bootstrap_resamples
        << " resamples). A total index near 0 means the input can be fixed at any value without changing the output's "
           "variance; S<sub>Ti</sub> − S<sub>i</sub> is what it does through interactions. Runs that did not stop "
           "enter <code>stop_distance_m</code> at the distance where they ended (a lower bound). Faults enter through "
           "their presence (<code>.present</code>) and each drawn parameter.</p>\n";
    for (const ConfigurationStatistics& c : statistics.configurations)
        for (const OutputSensitivity& o : c.sensitivity)
            write_output(out, o, inputs, std::string(configuration_info(c.configuration).id));
}

}  // namespace isbs
