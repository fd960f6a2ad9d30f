// `isbs plan FILE`: what a campaign will cost and prove before it runs (campaign_plan.h),
// with its wall time estimated from a short timing sample on this machine: a few runs
// of every stratum in every configuration, through the campaign engine, give seconds
// per integrator step and each stratum's steps per landing.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "allocation.h"
#include "campaign_file.h"
#include "campaign_plan.h"
#include "checkpoint.h"
#include "command_options.h"
#include "commands.h"
#include "engine.h"
#include "interrupt_handlers.h"
#include "json_text.h"
#include "record_reader.h"

namespace isbs::cli {
namespace {

/// The timing sample: at least this many runs of every stratum, and at least
/// kSampleLandings landings per configuration (a handful of landings measures thread
/// start-up and half-empty SIMD lanes, not the cost of a landing).
constexpr long kSampleRuns = 3;
constexpr long kSampleLandings = 64;

struct PlanOptions {
    std::string file;
    int threads = 0;
    bool json = false;
};

struct WallTimeEstimate {
    double seconds = 0;        ///< the whole campaign on `threads` threads of this machine
    int threads = 1;
    long sample_landings = 0;
    double sample_seconds = 0;
    bool interrupted = false;  ///< Ctrl-C or SIGTERM stopped the sample: no estimate
};

/// Runs the campaign's own first runs of every stratum (the same landings; drawn at
/// random under an lhs or sobol design, whose points need the whole design) and
/// scales the sample's wall time by the steps the whole campaign will integrate.
WallTimeEstimate estimate_wall_time(const Campaign& campaign, int threads) {
    Campaign sample = campaign;
    sample.allocation = RunAllocation::equal;
    sample.target.reset();
    sample.design = SampleDesign::random;
    sample.replicates = 1;
    const auto strata_count = static_cast<long>(campaign_strata(campaign).size());
    sample.runs = std::min(std::max(kSampleRuns, (kSampleLandings + strata_count - 1) / strata_count), campaign.runs);
    apply_allocation(sample);
    const auto path = std::filesystem::temp_directory_path() /
                      ("isbs-plan-" + std::to_string(::getpid()) + ".bin");
    WallTimeEstimate estimate;
    estimate.threads = threads;
    const std::vector<Stratum> strata = campaign_strata(campaign);
    std::vector<std::vector<int>> sources;
    for (const Configuration c : campaign.configurations) sources.push_back(source_strata(campaign, strata, c));
    std::vector<double> steps(strata.size() * campaign.configurations.size(), 0.0);
    const InterruptHandlers handlers;  // from before the sample's file exists to its end
    Checkpoint checkpoint(path.string(), RecordCodec(sample), false);
    // Unlinked at once, used through its descriptor: no interruption or kill leaves it behind.
    std::filesystem::remove(path);
    EngineOptions options;
    options.threads = threads;
    options.interrupt = &interrupt_requested();
    const EngineResult result = run_campaign(sample, checkpoint, options);
    estimate.interrupted = result.interrupted;
    if (estimate.interrupted) return estimate;
    estimate.sample_seconds = result.wall_time_s;
    for_each_record(sample, checkpoint, sample.runs, [&](const RunRecord& r) {
        const auto c = static_cast<std::size_t>(r.configuration);
        if (sources[c][static_cast<std::size_t>(r.stratum)] != r.stratum) return;  // reused, not simulated
        steps[static_cast<std::size_t>(r.stratum) * campaign.configurations.size() + c] +=
            static_cast<double>(r.landing.integrator.accepted_steps);
        ++estimate.sample_landings;
    });
    double sample_steps = 0, campaign_steps = 0;
    for (std::size_t s = 0; s < strata.size(); ++s)
        for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
            const double stratum_steps = steps[s * campaign.configurations.size() + c];
            sample_steps += stratum_steps;
            campaign_steps += stratum_steps / static_cast<double>(sample.stratum_runs[s]) *
                              static_cast<double>(campaign.stratum_runs[s]);
        }
    estimate.seconds = sample_steps > 0 ? estimate.sample_seconds * campaign_steps / sample_steps : 0.0;
    return estimate;
}

/// The estimate on `cores` cores of this kind (the engine scales with cores; the
/// sample's own thread count measured the per-core cost).
double on_cores(const WallTimeEstimate& estimate, int cores) {
    return estimate.seconds * estimate.threads / cores;
}

std::string duration_text(double seconds) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    if (seconds < 120) out << seconds << " s";
    else if (seconds < 7200) out << seconds / 60 << " min";
    else if (seconds < 172800) out << seconds / 3600 << " h";
    else out << seconds / 86400 << " days";
    return out.str();
}

constexpr int kCoreCounts[] = {1, 2, 8, 64, 512};

/// A subset campaign's plan: its cost is adaptive, so only the cost of a level and the
/// most it can spend (no timing sample).
int plan_subset(const Campaign& campaign, bool json) {
    if (!json) {
        std::cout << "campaign " << campaign.name << " (subset)\n" << subset_plan_line(campaign) << "\n";
        return 0;
    }
    const SubsetSettings& s = campaign.subset;
    nlohmann::ordered_json j{{"campaign", campaign.name},
                             {"file", campaign.file},
                             {"mode", mode_name(campaign.mode)},
                             {"samples_per_level", s.samples_per_level},
                             {"level_probability", s.level_probability},
                             {"max_levels", s.max_levels},
                             {"max_landings_per_configuration", subset_max_landings(campaign)},
                             {"levels", "adaptive: about log P / log level_probability, not known in advance"}};
    std::cout << json_text(j);
    return 0;
}

int run_plan(const PlanOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    if (campaign.mode == CampaignMode::subset) return plan_subset(campaign, options.json);
    const CampaignPlan plan = plan_campaign(campaign);
    const int threads =
        options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const WallTimeEstimate time = estimate_wall_time(campaign, threads);
    if (time.interrupted) {
        std::cerr << "isbs: interrupted during the timing sample; nothing written\n";
        return 130;
    }
    const auto id = [](Configuration c) { return std::string(configuration_info(c).id); };

    if (options.json) {
        nlohmann::ordered_json j;
        j["campaign"] = campaign.name;
        j["file"] = campaign.file;
        j["mode"] = mode_name(campaign.mode);
        j["allocation"] = campaign.allocation == RunAllocation::target ? "target" : "equal";
        if (campaign.target) {
            nlohmann::ordered_json configurations = nlohmann::ordered_json::array();
            for (const Configuration c : campaign.target->configurations) configurations.push_back(id(c));
            j["target"] = {{"upper", campaign.target->upper},
                           {"per", campaign.target->per == CriterionPer::flight_hour ? "flight-hour" : "landing"},
                           {"per_landing", target_per_landing(campaign)},
                           {"configurations", configurations}};
        }
        nlohmann::ordered_json strata = nlohmann::ordered_json::array();
        for (const PlannedStratum& s : plan.strata) {
            nlohmann::ordered_json inert = nlohmann::ordered_json::array(), landings_of = nlohmann::ordered_json::object();
            for (const Configuration c : s.inert_in) inert.push_back(id(c));
            for (std::size_t c = 0; c < campaign.configurations.size(); ++c)
                landings_of[id(campaign.configurations[c])] = s.landings_of[c];
            strata.push_back({{"label", s.label}, {"weight", s.weight}, {"runs", s.runs}, {"inert_in", inert},
                              {"landings_of", landings_of}});
        }
        j["strata"] = strata;
        nlohmann::ordered_json per_configuration, per_landing, per_hour, equal_landings;
        for (const ConfigurationPlan& c : plan.configurations) {
            per_configuration[id(c.configuration)] = c.landings;
            per_landing[id(c.configuration)] = c.zero_event_upper_per_landing;
            per_hour[id(c.configuration)] = c.zero_event_upper_per_flight_hour;
            equal_landings[id(c.configuration)] = c.equal_landings;
        }
        j["landings_per_configuration"] = per_configuration;
        j["landings_total"] = plan.landings_total;
        j["zero_event_upper_bound"] = {{"per_landing", per_landing}, {"per_flight_hour", per_hour}};
        if (campaign.target) {
            j["equal_allocation"] = {{"runs_per_stratum", plan.configurations.front().equal_runs_per_stratum},
                                     {"landings_per_configuration", equal_landings}};
        }
        j["estimated_wall_time_s"] = time.seconds;
        nlohmann::ordered_json cores;
        for (const int n : kCoreCounts) cores[std::to_string(n)] = on_cores(time, n);
        j["estimate"] = {{"threads", time.threads},
                         {"sample_landings", time.sample_landings},
                         {"sample_wall_time_s", time.sample_seconds},
                         {"wall_time_s_on_cores", cores}};
        std::cout << json_text(j);
        return 0;
    }

    std::cout << "campaign " << campaign.name << " (" << mode_name(campaign.mode)
              << (campaign.allocation == RunAllocation::target ? ", allocation target" : "") << ")\n";
    if (campaign.target) {
        std::cout << "target: failure risk upper bound <= " << campaign.target->upper << " per "
                  << (campaign.target->per == CriterionPer::flight_hour ? "flight hour" : "landing") << " in";
        for (const Configuration c : campaign.target->configurations) std::cout << " " << id(c);
        std::cout << ", if no attributable event occurs\n";
    }
    if (campaign.mode == CampaignMode::stratified) {
        std::cout << "\n" << std::left << std::setw(52) << "stratum" << std::right << std::setw(12) << "weight"
                  << std::setw(12) << "runs" << "  landings in each configuration\n";
        for (const PlannedStratum& s : plan.strata) {
            std::cout << std::left << std::setw(52) << s.label << std::right << std::setw(12) << std::setprecision(3)
                      << s.weight << std::setw(12) << s.runs << " ";
            for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
                const std::string& of = s.landings_of[c];
                std::cout << " " << id(campaign.configurations[c]) << ": "
                          << (of == s.label ? "simulated" : of == "no-fault" ? "inert" : "= " + of);
            }
            std::cout << "\n";
        }
    }
    std::cout << "\n";
    for (const ConfigurationPlan& c : plan.configurations) {
        std::cout << std::left << std::setw(20) << id(c.configuration) << std::right << std::setw(14) << c.landings
                  << " landings";
        if (campaign.mode == CampaignMode::stratified)
            std::cout << "; upper bound if no attributable event: " << std::setprecision(3)
                      << c.zero_event_upper_per_landing << " per landing, " << c.zero_event_upper_per_flight_hour
                      << " per flight hour";
        if (campaign.target)
            std::cout << " (allocation equal: " << c.equal_runs_per_stratum << " runs per stratum, " << c.equal_landings
                      << " landings)";
        std::cout << "\n";
    }
    std::cout << std::left << std::setw(20) << "total" << std::right << std::setw(14) << plan.landings_total
              << " landings\n\nestimated wall time (from " << time.sample_landings << " sample landings in "
              << std::setprecision(3) << time.sample_seconds << " s on " << time.threads << " threads): "
              << duration_text(time.seconds) << " here";
    for (const int n : kCoreCounts) std::cout << "; " << duration_text(on_cores(time, n)) << " on " << n;
    std::cout << " cores\n";
    return 0;
}

}  // namespace

Command add_plan(CLI::App& app) {
    auto options = std::make_shared<PlanOptions>();
    app.add_option("file", options->file, "campaign file (TOML; see campaigns/README.md)")->required();
    add_threads_option(app, options->threads, "threads of the timing sample (default: all cores)");
    app.add_flag("--json", options->json, "print the plan as one JSON object");
    return [options] { return run_plan(*options); };
}

}  // namespace isbs::cli
