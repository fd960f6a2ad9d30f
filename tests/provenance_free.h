#pragma once
// A campaign's output text without its provenance (the build, host, time and wall
// times, which differ between runs of the same campaign): what must be byte-identical
// across the front doors, thread counts and shards.

#include <regex>
#include <string>

namespace isbs::test {

/// summary.json without its "provenance" object.
inline std::string without_provenance(const std::string& summary) {
    return std::regex_replace(summary, std::regex("\"provenance\": \\{[^}]*\\}"), "");
}

/// report.html up to its provenance section.
inline std::string report_without_provenance(const std::string& html) {
    return html.substr(0, html.find("id=provenance"));
}

}  // namespace isbs::test
