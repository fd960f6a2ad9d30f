#include "subset_campaign.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "memory_budget.h"
#include "sampler.h"

namespace isbs {

double normal_to_uniform(double z) {
    const double u = 0.5 * std::erfc(-z / std::numbers::sqrt2);
    return std::clamp(u, std::numeric_limits<double>::denorm_min(), 1.0 - 0x1p-53);
}

void subset_run_spec(const Campaign& campaign, std::span<const double> z, Configuration configuration, RunSpec& spec) {
    spec.plant = campaign.scenario.parameters;
    spec.runway.clear();
    spec.faults.clear();
    spec.configuration = configuration;
    for (std::size_t j = 0; j < campaign.inputs.size(); ++j) set_input(campaign.inputs[j], normal_to_uniform(z[j]), spec);
}

double subset_response(const LandingResult& landing) {
    return landing.status == LandingStatus::ok ? landing.stop_distance_m : std::numeric_limits<double>::infinity();
}

double subset_campaign_memory_bytes(const Campaign& campaign) {
    const auto n = static_cast<double>(campaign.settings<SubsetSettings>().samples_per_level);
    const auto d = static_cast<double>(campaign.inputs.size());
    const auto kept_levels = static_cast<double>(campaign.configurations.size()) * campaign.settings<SubsetSettings>().max_levels;
    const double per_sample = 2 * (d + 1) * sizeof(double) + sizeof(std::size_t) + sizeof(RunSpec) + sizeof(RunOutcome);
    return n * per_sample + kept_levels * n * sizeof(double);
}

void check_subset_campaign_fits(const Campaign& campaign) {
    check_fits_in_memory({campaign.file, 0, "campaign.samples_per_level"},
                         "samples_per_level " + std::to_string(campaign.settings<SubsetSettings>().samples_per_level) + " in up to " +
                             std::to_string(campaign.settings<SubsetSettings>().max_levels) + " levels (max_levels) for " +
                             std::to_string(campaign.configurations.size()) + " configurations",
                         subset_campaign_memory_bytes(campaign), "fewer samples_per_level or max_levels");
}

std::vector<SubsetOutcome> run_subset_campaign(const Campaign& campaign, const LandingBatchOptions& options) {
    const ControllerDesign design = design_controller(campaign.scenario.parameters);
    const IntegratorSettings settings = integrator_settings(campaign.scenario.parameters);
    const std::size_t dimensions = campaign.inputs.size();
    std::vector<RunSpec> runs;
    std::vector<RunOutcome> outcomes;
    std::vector<SubsetOutcome> results;
    for (const Configuration configuration : campaign.configurations) {
        SubsetOutcome result{.configuration = configuration};
        const BatchResponse response = [&](std::span<const double> points, std::span<double> responses) {
            runs.resize(responses.size());
            outcomes.resize(responses.size());
            for (std::size_t i = 0; i < responses.size(); ++i)
                subset_run_spec(campaign, points.subspan(i * dimensions, dimensions), configuration, runs[i]);
            run_landing_batch(runs, design, settings, options, outcomes);
            for (std::size_t i = 0; i < responses.size(); ++i) {
                responses[i] = subset_response(outcomes[i].landing);
                if (outcomes[i].landing.status == LandingStatus::numerical_failure) ++result.numerical_failures;
            }
        };
        result.run = subset_simulation(dimensions, campaign.runway_length_m, response, campaign.settings<SubsetSettings>());
        results.push_back(std::move(result));
    }
    return results;
}

}  // namespace isbs
