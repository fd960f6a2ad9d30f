// `isbs report DIR`: rebuilds report.html, junit.xml, cutsets.csv and fault_trees.xml of
// a finished campaign from its records (reports/campaign_report.h), without re-running it.

#include <iostream>
#include <memory>

#include "campaign_report.h"
#include "commands.h"

namespace isbs::cli {
namespace {

struct ReportOptions {
    std::string dir;
    std::string campaign;
};

int run_report(const ReportOptions& options) {
    const WrittenCampaign report = report_campaign_folder(options.dir, options.campaign);
    std::cout << "report: " << options.dir << "/report.html\n";
    return report.statistics.all_criteria_hold ? 0 : 1;
}

}  // namespace

Command add_report(CLI::App& app) {
    auto options = std::make_shared<ReportOptions>();
    app.add_option("dir", options->dir, "a finished campaign's output folder")->required();
    app.add_option("--campaign", options->campaign, "the campaign file (default: the one summary.json names)");
    return [options] { return run_report(*options); };
}

}  // namespace isbs::cli
