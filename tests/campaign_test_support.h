#pragma once
// Running campaigns inside tests: into a temporary checkpoint, outputs as strings.

#include <sstream>
#include <string>

#include "campaign_file.h"
#include "campaign_statistics.h"
#include "checkpoint.h"
#include "cli_runner.h"
#include "engine.h"
#include "record_codec.h"
#include "runs_csv.h"

namespace isbs::test {

inline std::string test_campaign(const std::string& name) {
    return std::string(ISBS_SOURCE_DIR) + "/tests/campaigns/" + name;
}

struct CampaignRun {
    EngineResult result;
    std::string runs_csv;
    CampaignStatistics statistics;
};

/// Runs `campaign` with `threads` into a fresh checkpoint (or `checkpoint_path`, resumed).
inline CampaignRun run_in_process(const Campaign& campaign, int threads, const std::string& checkpoint_path = "",
                                  bool resume = false, const std::atomic<bool>* interrupt = nullptr,
                                  std::function<void(const EngineProgress&)> progress = nullptr) {
    const std::string path = checkpoint_path.empty() ? make_temp_dir() + "/checkpoint.bin" : checkpoint_path;
    Checkpoint checkpoint(path, RecordCodec(campaign), resume);
    EngineOptions options;
    options.threads = threads;
    options.interrupt = interrupt;
    options.progress = std::move(progress);
    CampaignRun run;
    run.result = run_campaign(campaign, checkpoint, options);
    if (run.result.interrupted) return run;
    std::ostringstream csv;
    const std::vector<Rows> rows = write_runs_csv(csv, campaign, checkpoint, run.result.runs_done);
    run.runs_csv = csv.str();
    run.statistics = campaign_statistics(campaign, rows, run.result.runs_done);
    return run;
}

}  // namespace isbs::test
