#include "sample_design.h"

#include <algorithm>

#include "pick_freeze.h"
#include "random_stream.h"

namespace isbs {
namespace {

/// More than one category has a positive weight.
bool varies(const CategoricalDistribution& d) {
    return std::count_if(d.weights.begin(), d.weights.end(), [](double w) { return w > 0; }) > 1;
}

/// More than one value can come out of `d`: any kind but fixed, and a categorical
/// with more than one category of positive weight.
bool varies(const Distribution& d) {
    if (std::holds_alternative<FixedDistribution>(d)) return false;
    const auto* categorical = std::get_if<CategoricalDistribution>(&d);
    return !categorical || varies(*categorical);
}

double stream_uniform(unsigned long long seed, std::uint64_t stream, long index) {
    return RandomStream(seed, stream, static_cast<std::uint64_t>(index)).uniform();
}

}  // namespace

std::vector<RunDraw> run_draws(const Campaign& campaign) {
    std::vector<RunDraw> draws;
    for (const CampaignInput& input : campaign.inputs)
        draws.push_back({input.key, stream_id("input:" + input.key), varies(input.distribution)});
    for (const CampaignFault& fault : campaign.faults) {
        const std::string stream = "fault:" + fault.name + ":";
        const bool chance = fault.probability > 0 && fault.probability < 1;
        draws.push_back({fault.name + ".present", stream_id(stream + "present"), chance});
        draws.push_back({fault.name + ".onset_s", stream_id(stream + "onset"), varies(fault.onset_s)});
        for (const FaultParameterDraw& parameter : fault.parameters)
            draws.push_back({fault.name + "." + parameter.key, stream_id(stream + parameter.key),
                             varies(parameter.distribution)});
        if (!fault.mode.names.empty())
            draws.push_back({fault.name + ".mode", stream_id(stream + "mode"), varies(fault.mode)});
    }
    return draws;
}

std::vector<std::string> uncertain_draw_labels(const Campaign& campaign) {
    std::vector<std::string> labels;
    for (const RunDraw& draw : run_draws(campaign))
        if (draw.uncertain) labels.push_back(draw.label);
    return labels;
}

RunUniforms::RunUniforms(const Campaign& campaign) : campaign_(campaign), draws_(run_draws(campaign)) {
    for (std::size_t i = 0; i < draws_.size(); ++i)
        if (draws_[i].uncertain) uncertain_.push_back(i);
    if (!campaign.replicated_design() || uncertain_.empty()) return;
    const MonteCarloSettings& design = campaign.settings<MonteCarloSettings>();
    points_per_replicate_ = campaign.runs / design.replicates;
    for (int r = 0; r < design.replicates; ++r) {
        const std::string replicate = std::to_string(r);
        if (design.design == SampleDesign::lhs)
            lhs_.emplace_back(campaign.seed, stream_id("design:lhs:" + replicate), points_per_replicate_,
                              uncertain_.size());
        else
            sobol_.emplace_back(campaign.seed, stream_id("design:sobol:" + replicate), uncertain_.size());
    }
}

void RunUniforms::fill(long run, std::span<double> out, std::vector<double>& scratch) const {
    const auto seed = campaign_.seed;
    const std::size_t d = uncertain_.size();
    if (const auto* sensitivity = campaign_.settings_if<SensitivitySettings>()) {
        // The draws with one value from their stream at the run itself, the uncertain ones from the pick-freeze cell.
        for (std::size_t i = 0; i < draws_.size(); ++i)
            if (!draws_[i].uncertain) out[i] = stream_uniform(seed, draws_[i].stream, run);
        const PickFreezeCell cell = pick_freeze_cell(run, sensitivity->base_samples);
        scratch.resize(3 * d);
        const std::span<double> design_point(scratch.data(), 2 * d), point(scratch.data() + 2 * d, d);
        for (std::size_t j = 0; j < d; ++j) {
            design_point[j] = stream_uniform(seed, draws_[uncertain_[j]].stream, 2 * cell.row);
            design_point[d + j] = stream_uniform(seed, draws_[uncertain_[j]].stream, 2 * cell.row + 1);
        }
        pick_freeze_point(design_point, cell.block, point);
        for (std::size_t j = 0; j < d; ++j) out[uncertain_[j]] = point[j];
        return;
    }
    for (std::size_t i = 0; i < draws_.size(); ++i) out[i] = stream_uniform(seed, draws_[i].stream, run);
    if (lhs_.empty() && sobol_.empty()) return;
    const auto replicate = static_cast<std::size_t>(run / points_per_replicate_);
    const long point_index = run % points_per_replicate_;
    scratch.resize(d);
    if (!lhs_.empty())
        lhs_[replicate].point(point_index, scratch);
    else
        sobol_[replicate].point(static_cast<std::uint64_t>(point_index), scratch);
    for (std::size_t j = 0; j < d; ++j) out[uncertain_[j]] = scratch[j];
}

}  // namespace isbs
