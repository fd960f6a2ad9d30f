#include "campaign_outputs.h"

#include <unistd.h>

#include <ctime>
#include <iostream>

#include "atomic_file.h"
#include "campaign_statistics.h"
#include "configurations.h"
#include "html_report.h"
#include "runs_csv.h"
#include "version.h"
#include "text.h"

namespace isbs::cli {

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

namespace {

std::string host_name() {
    char name[256] = {};
    return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

void print_summary(const Campaign& campaign, const CampaignStatistics& s, const std::string& out) {
    for (const auto& c : s.configurations)
        std::cout << configuration_info(c.configuration).id << ": " << c.runs << " runs, P(overrun) "
                  << c.overrun.probability << " [" << c.overrun.ci_low << ", " << c.overrun.ci_high << "], stop p99 "
                  << c.stop_distance_m.p99 << " m, " << c.numerical_failures << " numerical failures\n";
    for (const auto& r : s.criteria)
        std::cout << (r.holds ? "PASS " : "FAIL ") << r.criterion->name << " ["
                  << configuration_info(r.configuration).id << "]: " << r.criterion->metric.name << " = "
                  << (r.undefined.empty() ? shortest_text(r.value) : r.undefined)
                  << (r.bound ? " (bound " + shortest_text(*r.bound) + ")" : "")
                  << (r.criterion->max ? " <= " + shortest_text(*r.criterion->max) : "")
                  << (r.criterion->min ? " >= " + shortest_text(*r.criterion->min) : "") << '\n';
    std::cout << "campaign " << campaign.name << ": " << (s.all_criteria_hold ? "all criteria hold" : "CRITERIA FAIL")
              << "; report: " << out << "/report.html\n";
}

}  // namespace


Provenance make_provenance(int threads, const std::string& started_utc, double wall_time_s, bool stopped_early) {
    return {ISBS_VERSION, ISBS_GIT_COMMIT, "g++ " __VERSION__, host_name(), started_utc, threads, wall_time_s,
            stopped_early};
}

int write_campaign_outputs(const std::string& out, const Campaign& campaign, const Checkpoint& records, long runs_done,
                           const Provenance& provenance) {
    const CampaignStatistics statistics = campaign_statistics(campaign, records, runs_done);
    AtomicFile csv(out + "/runs.csv");
    write_runs_csv(csv.stream(), campaign, records, runs_done);
    csv.commit();
    AtomicFile summary(out + "/summary.json");
    summary.stream() << summary_json(campaign, statistics, provenance).dump(2) << '\n';
    summary.commit();
    write_report_files(out, campaign, records, statistics, provenance);
    print_summary(campaign, statistics, out);
    return statistics.all_criteria_hold ? 0 : 1;
}

}  // namespace isbs::cli
