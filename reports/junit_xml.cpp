#include "junit_xml.h"

#include "atomic_file.h"
#include "configurations.h"

namespace isbs {

std::string xml_escape(std::string_view text) {
    std::string escaped;
    for (const char c : text) {
        switch (c) {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            case '\'': escaped += "&apos;"; break;
            case '\t':
            case '\n':
            case '\r': escaped += c; break;
            default:  // other control characters are not allowed in XML 1.0, not even escaped
                escaped += static_cast<unsigned char>(c) < 0x20 ? std::string("\uFFFD") : std::string(1, c);
        }
    }
    return escaped;
}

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
        if (r.holds) {
            out << "/>\n";
            continue;
        }
        std::string message = r.criterion->metric + " = " + (r.undefined.empty() ? format_number(r.value) : r.undefined);
        if (r.bound) message += " (confidence bound " + format_number(*r.bound) + ")";
        if (r.criterion->max) message += ", limit max " + format_number(*r.criterion->max);
        if (r.criterion->min) message += ", limit min " + format_number(*r.criterion->min);
        if (r.criterion->per == CriterionPer::flight_hour) message += " per flight hour";
        out << ">\n      <failure type=\"criterion\" message=\"" << xml_escape(message) << "\">" << xml_escape(message)
            << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n</testsuites>\n";
}

}  // namespace isbs
