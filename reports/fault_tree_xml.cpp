#include "fault_tree_xml.h"

#include "atomic_file.h"
#include "configurations.h"
#include "junit_xml.h"
#include "text.h"

namespace isbs {
namespace {

struct TreeKind {
    const char* suffix;      ///< appended to the configuration's identifier
    const char* meaning;
    bool upper;
};

constexpr TreeKind kTrees[] = {
    {"", "estimate of the failure risk P(attributable overrun) per landing", false},
    {"_upper", "upper confidence bound of the failure risk P(attributable overrun) per landing", true},
};

void write_label(std::ostream& out, const std::string& indent, std::string_view text) {
    out << indent << "<label>" << xml_escape(text) << "</label>\n";
}

void write_attribute(std::ostream& out, const std::string& name, const std::string& value) {
    out << "<attribute name=\"" << name << "\" value=\"" << xml_escape(value) << "\"/>";
}

void write_basic_event(std::ostream& out, const std::string& indent, const std::string& name, std::string_view label,
                       double probability) {
    out << indent << "<define-basic-event name=\"" << name << "\">\n";
    write_label(out, indent + "  ", label);
    out << indent << "  <float value=\"" << shortest_text(probability) << "\"/>\n" << indent << "</define-basic-event>\n";
}

/// The faults of a combination, as basic-event references.
void write_fault_events(std::ostream& out, const Campaign& campaign, std::uint64_t mask) {
    for (std::size_t i = 0; i < campaign.faults.size(); ++i)
        if ((mask >> i) & 1U) out << "<basic-event name=\"" << mef_identifier(campaign.faults[i].name) << "\"/>";
}

void write_tree(std::ostream& out, const Campaign& campaign, const ConfigurationStatistics& c, const TreeKind& kind) {
    const std::string config(configuration_info(c.configuration).id);
    const std::string tree = mef_identifier(config) + kind.suffix;
    const FailureCutSets& cuts = c.cut_sets;
    const std::size_t terms = kind.upper ? cuts.combinations.size() : static_cast<std::size_t>(cuts.cut_set_count);
    const bool unsampled = kind.upper && cuts.unsampled_mass > 0;
    out << "  <define-fault-tree name=\"" << tree << "\">\n";
    write_label(out, "    ", config + ": " + kind.meaning);
    out << "    <attributes>";
    write_attribute(out, "configuration", config);
    write_attribute(out, "top-event", shortest_text(kind.upper ? cuts.upper : cuts.estimate));
    write_attribute(out, "method", cuts.method);
    // Equal to top-event except in monte-carlo mode, where the summary's is the plain k/n.
    write_attribute(out, "summary-failure-overrun",
                    shortest_text(kind.upper ? c.failure_overrun.ci_high : c.failure_overrun.probability));
    out << "</attributes>\n    <define-gate name=\"" << tree << "_top\">\n";
    write_label(out, "      ", "attributable overrun, " + config);
    if (terms == 0 && !unsampled) {
        out << "      <basic-event name=\"" << tree << "_none\"/>\n    </define-gate>\n";
        write_basic_event(out, "    ", tree + "_none", "no attributable overrun observed and no mass unsampled", 0.0);
        out << "  </define-fault-tree>\n";
        return;
    }
    out << "      <or>";
    for (std::size_t k = 0; k < terms; ++k) out << "<gate name=\"" << tree << "_cs" << k + 1 << "\"/>";
    if (unsampled) out << "<basic-event name=\"" << tree << "_unsampled\"/>";
    out << "</or>\n    </define-gate>\n";
    for (std::size_t k = 0; k < terms; ++k) {
        const CutSet& cut = cuts.combinations[k];
        const std::string gate = tree + "_cs" + std::to_string(k + 1);
        out << "    <define-gate name=\"" << gate << "\">\n";
        write_label(out, "      ", cut.label);
        out << "      <attributes>";
        write_attribute(out, "combination-probability", shortest_text(cut.weight));
        write_attribute(out, "runs", std::to_string(cut.trials));
        write_attribute(out, "attributable-overruns", std::to_string(cut.events));
        write_attribute(out, "contribution", shortest_text(kind.upper ? cut.upper_contribution : cut.contribution));
        write_attribute(out, "minimal", cut.events == 0 ? "no events" : cut.minimal ? "yes" : "no");
        out << "</attributes>\n      <and>";
        write_fault_events(out, campaign, cut.mask);
        out << "<basic-event name=\"" << gate << "_condition\"/></and>\n    </define-gate>\n";
        write_basic_event(out, "    ", gate + "_condition",
                          std::string(kind.upper ? "upper bound (Bonferroni level) of " : "") +
                              "P(attributable overrun | " + cut.label + "), " + config,
                          kind.upper ? cut.upper_conditional : cut.conditional.probability);
    }
    if (unsampled)
        write_basic_event(out, "    ", tree + "_unsampled", "fault combinations without runs (all counted as failing)",
                          cuts.unsampled_mass);
    out << "  </define-fault-tree>\n";
}

}  // namespace

std::string mef_identifier(std::string_view text) {
    std::string id;
    for (const char ch : text) {
        const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-';
        id += keep ? ch : '_';
    }
    return id;
}

void write_fault_trees_xml(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics) {
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<opsa-mef>\n";
    write_label(out, "  ", "isbs campaign " + campaign.name + ": fault trees of the attributable overrun per landing");
    for (const ConfigurationStatistics& c : statistics.configurations)
        for (const TreeKind& kind : kTrees) write_tree(out, campaign, c, kind);
    out << "  <model-data>\n";
    for (const CampaignFault& fault : campaign.faults)
        write_basic_event(out, "    ", mef_identifier(fault.name), fault.name + ": probability per landing",
                          fault.probability);
    out << "  </model-data>\n</opsa-mef>\n";
}

}  // namespace isbs
