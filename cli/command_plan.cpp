// `isbs plan FILE`: what a campaign will cost and prove before it runs (campaign_plan.h),
// with its wall time estimated from a short timing sample on this machine
// (wall_time_estimate.h); --json prints reports/plan_json.h's object.

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "campaign_file.h"
#include "campaign_plan.h"
#include "command_options.h"
#include "commands.h"
#include "configurations.h"
#include "interrupt_handlers.h"
#include "json_text.h"
#include "plan_json.h"
#include "wall_time_estimate.h"

namespace isbs::cli {
namespace {

struct PlanOptions {
    std::string file;
    int threads = 0;
    bool json = false;
};

std::string duration_text(double seconds) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    if (seconds < 120) out << seconds << " s";
    else if (seconds < 7200) out << seconds / 60 << " min";
    else if (seconds < 172800) out << seconds / 3600 << " h";
    else out << seconds / 86400 << " days";
    return out.str();
}

/// A subset campaign's plan: its cost is adaptive, so only the cost of a level and the
/// most it can spend (no timing sample).
int plan_subset(const Campaign& campaign, bool json) {
    if (!json) {
        std::cout << "campaign " << campaign.name << " (subset)\n" << subset_plan_line(campaign) << "\n";
        return 0;
    }
    std::cout << json_text(subset_plan_json(campaign));
    return 0;
}

int run_plan(const PlanOptions& options) {
    const Campaign campaign = load_campaign(options.file);
    if (campaign.in_mode<SubsetSettings>()) return plan_subset(campaign, options.json);
    const CampaignPlan plan = plan_campaign(campaign);
    const int threads = threads_or_all_cores(options.threads);
    const WallTimeEstimate time = [&] {
        const InterruptHandlers handlers;  // from before the sample's file exists to its end
        return estimate_wall_time(campaign, threads, &interrupt_requested());
    }();
    if (time.interrupted) {
        std::cerr << "isbs: interrupted during the timing sample; nothing written\n";
        return 130;
    }
    const auto id = [](Configuration c) { return std::string(configuration_info(c).id); };

    if (options.json) {
        std::cout << json_text(plan_json(campaign, plan, time));
        return 0;
    }

    std::cout << "campaign " << campaign.name << " (" << mode_name(campaign.mode())
              << (campaign.allocation == RunAllocation::target ? ", allocation target" : "") << ")\n";
    if (campaign.target) {
        std::cout << "target: failure risk upper bound <= " << campaign.target->upper << " per "
                  << (campaign.target->per == CriterionPer::flight_hour ? "flight hour" : "landing") << " in";
        for (const Configuration c : campaign.target->configurations) std::cout << " " << id(c);
        std::cout << ", if no attributable event occurs\n";
    }
    if (campaign.in_mode<StratifiedSettings>()) {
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
        if (campaign.in_mode<StratifiedSettings>())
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
    for (const int n : kPlanCoreCounts) std::cout << "; " << duration_text(on_cores(time, n)) << " on " << n;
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
