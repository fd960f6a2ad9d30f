// `isbs replay FILE --run K`: one run of a campaign alone, with the same result as
// its row of runs.csv, optionally with a time trace.

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "campaign_file.h"
#include "commands.h"
#include "engine.h"
#include "input_error.h"
#include "json_text.h"
#include "runs_csv.h"
#include "trace.h"

namespace isbs::cli {
namespace {

struct ReplayOptions {
    std::string file;
    long run = 0;
    std::string configuration;
    std::string stratum;
    std::string trace_path;
    long trace_every = 1;
    bool json = false;
};

int run_replay(const ReplayOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    require_recorded_runs(campaign, "isbs replay");
    int configuration = 0;
    if (!options.configuration.empty()) {
        const Configuration kind = require_configuration(options.configuration, "--config");
        const auto at = std::find(campaign.configurations.begin(), campaign.configurations.end(), kind);
        if (at == campaign.configurations.end())
            throw InputError({"", 0, "--config"}, "'" + options.configuration + "' is not among the campaign's configurations");
        configuration = static_cast<int>(at - campaign.configurations.begin());
    }
    const std::vector<Stratum> strata = campaign_strata(campaign);
    int stratum = 0;
    if (!options.stratum.empty()) {
        std::string labels;
        stratum = -1;
        for (std::size_t s = 0; s < strata.size(); ++s) {
            labels += (labels.empty() ? "" : ", ") + strata[s].label;
            if (strata[s].label == options.stratum) stratum = static_cast<int>(s);
        }
        if (stratum < 0) throw InputError({"", 0, "--stratum"}, "unknown stratum '" + options.stratum + "' (strata: " + labels + ")");
    }
    const long runs = campaign.stratum_runs[static_cast<std::size_t>(stratum)];
    if (options.run < 0 || options.run >= runs)
        throw InputError({"", 0, "--run"}, "run " + std::to_string(options.run) + " out of range: allowed range [0, " +
                                               std::to_string(runs - 1) + "]" +
                                               (strata.size() > 1 ? " in stratum " + strata[static_cast<std::size_t>(stratum)].label : ""));

    RunRecord record;
    if (options.trace_path.empty()) {
        record = replay_run(campaign, stratum, options.run, configuration);
    } else {
        AtomicFile file(options.trace_path);
        // The trace's forces and flows are evaluated on the run's own plant (sampled inputs, runway, latent faults).
        const Parameters plant = run_plant(campaign, stratum, options.run);
        TraceWriter trace(file.stream(), plant, options.trace_every);
        record = replay_run(campaign, stratum, options.run, configuration, &trace);
        trace.finish();
        file.commit();
    }

    const std::vector<std::string> columns = run_columns(campaign);
    const std::vector<std::string> cells = run_cells(campaign, strata, record);
    if (options.json) {
        nlohmann::ordered_json j;
        for (std::size_t i = 0; i < columns.size(); ++i) j[columns[i]] = cells[i];
        std::cout << json_text(j);
    } else {
        for (std::size_t i = 0; i < columns.size(); ++i) std::cout << columns[i] << " = " << cells[i] << '\n';
    }
    return 0;
}

}  // namespace

Command add_replay(CLI::App& app) {
    auto options = std::make_shared<ReplayOptions>();
    app.add_option("file", options->file, "campaign file")->required();
    app.add_option("--run", options->run, "run index (within its stratum)")->required();
    app.add_option("--config", options->configuration, "configuration (default: the campaign's first)");
    app.add_option("--stratum", options->stratum, "stratum label (stratified campaigns; default: the first)");
    app.add_option("--trace", options->trace_path, "write a CSV time series of the run");
    app.add_option("--trace-every", options->trace_every, "write every N-th tick")->check(CLI::PositiveNumber);
    app.add_flag("--json", options->json, "print the run's runs.csv fields as one JSON object (values as text)");
    return [options] { return run_replay(*options); };
}

}  // namespace isbs::cli
