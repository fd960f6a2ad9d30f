#include "campaign_files.h"

#include "atomic_file.h"
#include "html_report.h"
#include "json_text.h"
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

}  // namespace

CampaignStatistics write_campaign_files(const std::string& out, const Campaign& campaign, const Checkpoint& records,
                                        long runs_done, const Provenance& provenance) {
    CampaignStatistics statistics = campaign_statistics(campaign, records, runs_done);
    AtomicFile csv(out + "/runs.csv");
    write_runs_csv(csv.stream(), campaign, records, runs_done);
    csv.commit();
    write_summary(out, campaign, statistics, provenance);
    write_report_files(out, campaign, records, statistics, provenance);
    return statistics;
}

CampaignStatistics write_subset_campaign_files(const std::string& out, const Campaign& campaign,
                                               const std::vector<SubsetOutcome>& outcomes, const Provenance& provenance) {
    CampaignStatistics statistics = subset_campaign_statistics(campaign, outcomes);
    write_summary(out, campaign, statistics, provenance);
    write_subset_report_files(out, campaign, statistics, provenance);
    return statistics;
}

}  // namespace isbs
