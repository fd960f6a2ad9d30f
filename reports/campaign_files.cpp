#include "campaign_files.h"

#include "atomic_file.h"
#include "html_report.h"
#include "runs_csv.h"

namespace isbs {

CampaignStatistics write_campaign_files(const std::string& out, const Campaign& campaign, const Checkpoint& records,
                                        long runs_done, const Provenance& provenance) {
    CampaignStatistics statistics = campaign_statistics(campaign, records, runs_done);
    AtomicFile csv(out + "/runs.csv");
    write_runs_csv(csv.stream(), campaign, records, runs_done);
    csv.commit();
    AtomicFile summary(out + "/summary.json");
    summary.stream() << summary_json(campaign, statistics, provenance).dump(2) << '\n';
    summary.commit();
    write_report_files(out, campaign, records, statistics, provenance);
    return statistics;
}

}  // namespace isbs
