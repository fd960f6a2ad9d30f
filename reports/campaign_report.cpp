#include "campaign_report.h"

#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "campaign_file.h"
#include "campaign_files.h"
#include "checkpoint.h"
#include "input_error.h"
#include "output_folder.h"
#include "provenance.h"
#include "record_codec.h"

namespace isbs {
namespace {

/// DIR/summary.json, parsed.
nlohmann::json read_summary(const std::string& dir) {
    const std::string path = dir + "/summary.json";
    std::ifstream in(path);
    if (!in) throw InputError({path, 0, ""}, "cannot read the file: is " + dir + " a finished campaign's output folder?");
    nlohmann::json summary;
    try {
        in >> summary;
    } catch (const nlohmann::json::exception& error) {
        throw InputError({path, 0, ""}, std::string("not a summary.json: ") + error.what());
    }
    return summary;
}

}  // namespace

WrittenCampaign report_campaign_folder(const std::string& dir, const std::string& campaign_file) {
    const nlohmann::json summary = read_summary(dir);
    auto loaded = std::make_unique<const Campaign>(
        load_campaign(campaign_file.empty() ? summary["campaign"]["file"].get<std::string>() : campaign_file));
    const Campaign& campaign = *loaded;
    require_recorded_runs(campaign, "isbs report");
    const long runs_done = summary["campaign"]["runs_done"].get<long>();
    const Checkpoint records(dir + "/records.bin", RecordCodec(campaign), true);
    const Provenance provenance = summary_provenance(summary["provenance"]);
    prepare_output_folder(dir, OutputFolderUse::report);
    CampaignStatistics statistics = write_report_files(dir, campaign, records, runs_done, provenance);
    return {std::move(loaded), std::move(statistics)};
}

}  // namespace isbs
