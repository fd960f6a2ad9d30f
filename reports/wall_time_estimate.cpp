#include "wall_time_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "allocation.h"
#include "checkpoint.h"
#include "engine.h"
#include "record_codec.h"
#include "record_reader.h"
#include "strata.h"

namespace isbs {
namespace {

/// The timing sample: at least this many runs of every stratum, and at least
/// kSampleLandings landings per configuration (a handful of landings measures thread
/// start-up and half-empty SIMD lanes, not the cost of a landing).
constexpr long kSampleRuns = 3;
constexpr long kSampleLandings = 64;

}  // namespace

WallTimeEstimate estimate_wall_time(const Campaign& campaign, int threads, const std::atomic<bool>* interrupt) {
    Campaign sample = campaign;
    sample.allocation = RunAllocation::equal;
    sample.target.reset();
    if (sample.in_mode<MonteCarloSettings>()) sample.mode_settings = MonteCarloSettings{};  // random design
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
    Checkpoint checkpoint(path.string(), RecordCodec(sample), false);
    // Unlinked at once, used through its descriptor: no interruption or kill leaves it behind.
    std::filesystem::remove(path);
    EngineOptions options;
    options.threads = threads;
    options.interrupt = interrupt;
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

double on_cores(const WallTimeEstimate& estimate, int cores) { return estimate.seconds * estimate.threads / cores; }

}  // namespace isbs
