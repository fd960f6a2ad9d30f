// `isbs run FILE`: a campaign, in parallel, checkpointed, resumable; writes runs.csv
// and summary.json and exits 0 when every criterion holds, 1 when one fails.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "atomic_file.h"
#include "campaign_file.h"
#include "campaign_statistics.h"
#include "commands.h"
#include "engine.h"
#include "html_report.h"
#include "progress.h"
#include "runs_csv.h"
#include "summary_json.h"
#include "version.h"

namespace isbs::cli {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

struct RunOptions {
    std::string file;
    std::string out;
    int threads = 0;
    bool resume = false;
};

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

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
                  << configuration_info(r.configuration).id << "]: " << r.criterion->metric << " = " << r.value
                  << (r.bound ? " (bound " + format_number(*r.bound) + ")" : "")
                  << (r.criterion->max ? " <= " + format_number(*r.criterion->max) : "")
                  << (r.criterion->min ? " >= " + format_number(*r.criterion->min) : "") << '\n';
    std::cout << "campaign " << campaign.name << ": " << (s.all_criteria_hold ? "all criteria hold" : "CRITERIA FAIL")
              << "; report: " << out << "/report.html\n";
}

int run_run(const RunOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    const std::string out = options.out.empty() ? "out/" + campaign.name : options.out;
    const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::filesystem::create_directories(out);

    const auto strata = campaign_strata(campaign);
    const RecordCodec codec(campaign.inputs.size(), campaign.faults.size());
    const std::size_t slots = strata.size() * static_cast<std::size_t>(campaign.runs) * campaign.configurations.size();
    const std::string checkpoint_path = out + "/checkpoint.bin";
    Checkpoint checkpoint(checkpoint_path, campaign.file_hash, codec.length(), slots, options.resume);

    const long items_total = static_cast<long>(strata.size()) * campaign.runs;
    ProgressReporter progress(items_total);
    EngineOptions engine;
    engine.threads = threads;
    engine.interrupt = &g_interrupted;
    engine.progress = [&](const EngineProgress& p) { progress.update(p); };
    const auto started = std::chrono::steady_clock::now();
    engine.stop_after_block = [&](long runs_done) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (campaign.max_wall_time_s && elapsed >= *campaign.max_wall_time_s) return true;
        return campaign.target_half_width &&
               overrun_half_width(campaign, checkpoint, runs_done) <= *campaign.target_half_width;
    };

    const std::string started_utc = utc_now();
    g_interrupted.store(false);
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    const EngineResult result = run_campaign(campaign, checkpoint, engine);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (result.interrupted) {
        std::cerr << "\nisbs: interrupted; finished runs are kept in " << checkpoint_path
                  << "; continue with: isbs run " << options.file << " --out " << out << " --resume\n";
        return 130;
    }
    progress.finish(result.wall_time_s);

    const CampaignStatistics statistics = campaign_statistics(campaign, checkpoint, result.runs_done);
    Provenance provenance{ISBS_VERSION, ISBS_GIT_COMMIT, "g++ " __VERSION__, host_name(), started_utc, threads,
                          result.wall_time_s, result.stopped_early};
    {
        AtomicFile csv(out + "/runs.csv");
        write_runs_csv(csv.stream(), campaign, checkpoint, result.runs_done);
        csv.commit();
        AtomicFile summary(out + "/summary.json");
        summary.stream() << summary_json(campaign, statistics, provenance).dump(2) << '\n';
        summary.commit();
    }
    write_report_files(out, campaign, checkpoint, statistics, provenance);
    // The finished records stay for `isbs report`; the checkpoint name means "unfinished".
    std::filesystem::rename(checkpoint_path, out + "/records.bin");
    print_summary(campaign, statistics, out);
    return statistics.all_criteria_hold ? 0 : 1;
}

}  // namespace

Command add_run(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    app.add_option("file", options->file, "campaign file (TOML; see campaigns/README.md)")->required();
    app.add_option("--out", options->out, "output folder (default: out/<campaign name>/)");
    app.add_option("--threads", options->threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
    app.add_flag("--resume", options->resume, "continue an interrupted campaign from its checkpoint");
    return [options] { return run_run(*options); };
}

}  // namespace isbs::cli
