#include "sampler.h"

#include <algorithm>

#include "parameter_table.h"

namespace isbs {

double set_input(const CampaignInput& input, double u, RunSpec& spec) {
    if (input.is_runway()) {
        const CategoricalDistribution& conditions = input.runway_conditions();
        const std::size_t category = conditions.category(u);
        spec.runway = conditions.names[category];
        return static_cast<double>(category);
    }
    const double value = isbs::sample(input.distribution, u);
    find_parameter(input.key)->field(spec.plant) = value;
    return value;
}

RunSampler::RunSampler(const Campaign& campaign) : campaign_(campaign), uniforms_(campaign) {
    for (const CampaignFault& fault : campaign.faults) {
        const double p = fault.probability;
        const auto* importance = campaign.settings_if<ImportanceSettings>();
        sampling_probability_.push_back(importance ? std::max(p, std::min(importance->bias * p, importance->cap)) : p);
    }
}

void RunSampler::sample(const Stratum& stratum, long run, SampledRun& out) const {
    out.weight = 1.0;
    out.spec.plant = campaign_.scenario.parameters;
    out.spec.runway.clear();
    out.spec.faults.clear();
    out.uniforms.resize(uniforms_.draws());
    uniforms_.fill(run, out.uniforms, out.design_scratch);
    std::size_t next_draw = 0;  // in run_draws order
    const auto u = [&] { return out.uniforms[next_draw++]; };

    // Uncertain inputs: the plant only (the controller keeps the scenario's values).
    out.inputs.resize(campaign_.inputs.size());
    for (std::size_t i = 0; i < campaign_.inputs.size(); ++i)
        out.inputs[i] = set_input(campaign_.inputs[i], u(), out.spec);

    // Faults: present by probability (or forced by the stratum); onsets and severities always drawn.
    out.faults.resize(campaign_.faults.size());
    for (std::size_t f = 0; f < campaign_.faults.size(); ++f) {
        const CampaignFault& fault = campaign_.faults[f];
        FaultDraw& d = out.faults[f];
        const double u_present = u();
        if (stratum.sampled_faults) {
            const double q = sampling_probability_[f];
            d.present = u_present < q;
            const double p = fault.probability;
            if (campaign_.in_mode<ImportanceSettings>()) out.weight *= d.present ? p / q : (1.0 - p) / (1.0 - q);
        } else {
            d.present = std::find(stratum.forced.begin(), stratum.forced.end(), static_cast<int>(f)) != stratum.forced.end();
        }
        d.onset_s = isbs::sample(fault.onset_s, u());
        FaultSpec spec = default_fault(fault.kind);
        spec.onset_s = d.onset_s;
        std::size_t severity = 0;
        for (std::size_t k = 0; k < fault.parameters.size(); ++k) {
            const double value = isbs::sample(fault.parameters[k].distribution, u());
            if (fault.parameters[k].key == "value") {
                spec.mode_value = value;
            } else {
                spec.severity[severity++] = value;
            }
        }
        if (!fault.mode.names.empty()) {
            const std::string& mode = fault.mode.names[fault.mode.category(u())];
            set_fault_parameter(spec, "mode", mode, {});
            const SensorModeInfo& info = fault_info(fault.kind).modes[static_cast<std::size_t>(spec.mode)];
            if (info.value_unit.empty()) spec.mode_value = 0.0;  // stuck, dropout: no value
        }
        d.severity = spec.severity;
        d.mode = spec.mode;
        d.mode_value = spec.mode_value;
        if (!d.present) continue;
        spec.text = fault.name;
        out.spec.faults.push_back(std::move(spec));
    }
}

}  // namespace isbs
