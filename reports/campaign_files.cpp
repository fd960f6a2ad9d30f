#include "campaign_files.h"

#include "atomic_file.h"
#include "cut_sets_csv.h"
#include "fault_tree_xml.h"
#include "html_report.h"
#include "json_text.h"
#include "junit_xml.h"
#include "runs_csv.h"
#include "subset_statistics.h"

namespace isbs {
namespace {

void write_summary(const std::string& out, const Campaign& campaign, const CampaignStatistics& statistics,
                   const Provenance& provenance) {
    AtomicFile summary(out + "/summary.json");
    summary.stream() << json_text(summary_json(campaign, statistics, provenance));
    summary.commit();
}

void write_junit(const std::string& out, const Campaign& campaign, const CampaignStatistics& statistics) {
    AtomicFile junit(out + "/junit.xml");
    write_junit_xml(junit.stream(), campaign, statistics);
    junit.commit();
}

/// report.html, junit.xml, cutsets.csv and fault_trees.xml from the rows and their statistics.
void write_report(const std::string& out, const Campaign& campaign, const std::vector<Rows>& rows,
                  const CampaignStatistics& statistics, const Provenance& provenance) {
    write_junit(out, campaign, statistics);
    AtomicFile cut_sets(out + "/cutsets.csv");
    write_cut_sets_csv(cut_sets.stream(), statistics);
    cut_sets.commit();
    AtomicFile fault_trees(out + "/fault_trees.xml");
    write_fault_trees_xml(fault_trees.stream(), campaign, statistics);
    fault_trees.commit();
    AtomicFile report(out + "/report.html");
    write_html_report(report.stream(), campaign, rows, statistics, provenance);
    report.commit();
}

}  // namespace

CampaignStatistics write_campaign_files(const std::string& out, const Campaign& campaign, const RecordStore& records,
                                        long runs_done, const Provenance& provenance) {
    AtomicFile csv(out + "/runs.csv");
    const std::vector<Rows> rows = write_runs_csv(csv.stream(), campaign, records, runs_done);
    csv.commit();
    CampaignStatistics statistics = campaign_statistics(campaign, rows, runs_done);
    write_summary(out, campaign, statistics, provenance);
    write_report(out, campaign, rows, statistics, provenance);
    return statistics;
}

CampaignStatistics write_report_files(const std::string& out, const Campaign& campaign, const RecordStore& records,
                                      long runs_done, const Provenance& provenance) {
    const std::vector<Rows> rows = read_rows(campaign, records, runs_done);
    CampaignStatistics statistics = campaign_statistics(campaign, rows, runs_done);
    write_report(out, campaign, rows, statistics, provenance);
    return statistics;
}

CampaignStatistics write_subset_campaign_files(const std::string& out, const Campaign& campaign,
                                               const std::vector<SubsetOutcome>& outcomes, const Provenance& provenance) {
    CampaignStatistics statistics = subset_campaign_statistics(campaign, outcomes);
    write_summary(out, campaign, statistics, provenance);
    write_junit(out, campaign, statistics);
    AtomicFile report(out + "/report.html");
    write_subset_html_report(report.stream(), campaign, statistics, provenance);
    report.commit();
    return statistics;
}

}  // namespace isbs
