#include "junit_xml.h"

#include "atomic_file.h"
#include "configurations.h"
#include "subset_statistics.h"
#include "text.h"

namespace isbs {

void write_junit_xml(std::ostream& out, const Campaign& campaign, const CampaignStatistics& s) {
    long failures = 0;
    for (const CriterionResult& r : s.criteria) failures += r.holds ? 0 : 1;
    const std::string suite = xml_escape(campaign.name);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites name=\"isbs\" tests=\"" << s.criteria.size() << "\" failures=\"" << failures << "\">\n"
        << "  <testsuite name=\"" << suite << "\" tests=\"" << s.criteria.size() << "\" failures=\"" << failures
        << "\" errors=\"0\" skipped=\"0\">\n";
    for (const CriterionResult& r : s.criteria) {
        const std::string configuration(configuration_info(r.configuration).id);
        out << "    <testcase classname=\"isbs." << suite << "." << xml_escape(configuration) << "\" name=\""
            << xml_escape(r.criterion->name + " [" + configuration + "]") << "\" time=\"0\"";
        // A subset estimate says what it is, pass or fail.
        const std::string estimate =
            r.cov ? r.criterion->metric.name + " = " + shortest_text(r.value) + " is an estimate with CoV " +
                        shortest_text(*r.cov) + ", not a confidence bound" +
                        (r.bound ? "; compared: estimate x (1 +- " + shortest_text(kSubsetCovMargin) +
                                       " CoV) = " + shortest_text(*r.bound)
                                 : "")
                  : "";
        if (r.holds) {
            out << (estimate.empty() ? "/>\n"
                                     : ">\n      <system-out>" + xml_escape(estimate) + "</system-out>\n    </testcase>\n");
            continue;
        }
        std::string message = r.criterion->metric.name + " = " + (r.undefined.empty() ? shortest_text(r.value) : r.undefined);
        if (r.cov) message = estimate + (r.undefined.empty() ? "" : " (" + r.undefined + ")");
        else if (r.bound) message += " (confidence bound " + shortest_text(*r.bound) + ")";
        if (r.criterion->max) message += ", limit max " + shortest_text(*r.criterion->max);
        if (r.criterion->min) message += ", limit min " + shortest_text(*r.criterion->min);
        if (r.criterion->per == CriterionPer::flight_hour) message += " per flight hour";
        out << ">\n      <failure type=\"criterion\" message=\"" << xml_escape(message) << "\">" << xml_escape(message)
            << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n</testsuites>\n";
}

}  // namespace isbs
