// `isbs report DIR`: rebuilds report.html and junit.xml of a finished campaign from
// its records, without re-running it (only the worst runs' traces are re-simulated).

#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "campaign_file.h"
#include "campaign_statistics.h"
#include "commands.h"
#include "html_report.h"
#include "input_error.h"
#include "output_folder.h"
#include "record_codec.h"

namespace isbs::cli {
namespace {

struct ReportOptions {
    std::string dir;
    std::string campaign;
};

int run_report(const ReportOptions& options) {
    const std::string summary_path = options.dir + "/summary.json";
    std::ifstream in(summary_path);
    if (!in) throw InputError({summary_path, 0, ""}, "cannot read the file: is " + options.dir + " a finished campaign's output folder?");
    nlohmann::json summary;
    try {
        in >> summary;
    } catch (const nlohmann::json::exception& error) {
        throw InputError({summary_path, 0, ""}, std::string("not a summary.json: ") + error.what());
    }
    const std::string file = options.campaign.empty() ? summary["campaign"]["file"].get<std::string>() : options.campaign;
    const Campaign campaign = load_campaign(file);
    require_recorded_runs(campaign, "isbs report");
    const long runs_done = summary["campaign"]["runs_done"].get<long>();

    const Checkpoint records(options.dir + "/records.bin", RecordCodec(campaign), true);
    const CampaignStatistics statistics = campaign_statistics(campaign, records, runs_done);

    const auto& p = summary["provenance"];
    Provenance provenance{p["version"], p["git_commit"], p["compiler"], p["host"], p["started_utc"],
                          p["threads"].get<int>(), p["wall_time_s"].get<double>(), p["stopped_early"].get<bool>(),
                          p.value("shards", 0), std::nullopt};
    if (p.contains("shards_wall_time_s") && p["shards_wall_time_s"].is_number())
        provenance.shards_wall_time_s = p["shards_wall_time_s"].get<double>();
    prepare_output_folder(options.dir, OutputFolderUse::report);
    write_report_files(options.dir, campaign, records, statistics, provenance);
    std::cout << "report: " << options.dir << "/report.html\n";
    return statistics.all_criteria_hold ? 0 : 1;
}

}  // namespace

Command add_report(CLI::App& app) {
    auto options = std::make_shared<ReportOptions>();
    app.add_option("dir", options->dir, "a finished campaign's output folder")->required();
    app.add_option("--campaign", options->campaign, "the campaign file (default: the one summary.json names)");
    return [options] { return run_report(*options); };
}

}  // namespace isbs::cli
