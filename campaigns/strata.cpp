#include "strata.h"

#include <algorithm>

namespace isbs {
namespace {

/// P(faults in `forced` present, all others absent) = Π_{i∈F} p_i Π_{i∉F} (1 − p_i).
double combination_probability(const Campaign& campaign, const std::vector<int>& forced) {
    double probability = 1.0;
    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        const double p = campaign.faults[i].probability;
        const bool present = std::find(forced.begin(), forced.end(), static_cast<int>(i)) != forced.end();
        probability *= present ? p : 1.0 - p;
    }
    return probability;
}

std::string combination_label(const Campaign& campaign, const std::vector<int>& forced) {
    if (forced.empty()) return "no-fault";
    std::string label;
    for (const int i : forced) label += (label.empty() ? "" : "+") + campaign.faults[static_cast<std::size_t>(i)].name;
    return label;
}

/// Appends every combination of `order` faults from index `first` on, lexicographically.
void enumerate(const Campaign& campaign, std::size_t order, std::size_t first, std::vector<int>& chosen,
               std::vector<Stratum>& strata) {
    if (chosen.size() == order) {
        strata.push_back({chosen, combination_probability(campaign, chosen), combination_label(campaign, chosen), false});
        return;
    }
    for (std::size_t i = first; i < campaign.faults.size(); ++i) {
        chosen.push_back(static_cast<int>(i));
        enumerate(campaign, order, i + 1, chosen, strata);
        chosen.pop_back();
    }
}

}  // namespace

std::vector<Stratum> campaign_strata(const Campaign& campaign) {
    if (campaign.mode != CampaignMode::stratified) return {Stratum{{}, 1.0, "all", true}};
    std::vector<Stratum> strata;
    std::vector<int> chosen;
    const auto max_order = std::min(static_cast<std::size_t>(campaign.max_order), campaign.faults.size());
    for (std::size_t order = 0; order <= max_order; ++order) enumerate(campaign, order, 0, chosen, strata);
    return strata;
}

double residual_mass(const Campaign& campaign) {
    if (campaign.mode != CampaignMode::stratified) return 0.0;
    // P(more than max_order faults) = Σ_{j > max_order} P(exactly j present), with the
    // counts' distribution built fault by fault (a sum of positive terms: no cancellation).
    std::vector<double> count_probability{1.0};
    for (const auto& fault : campaign.faults) {
        std::vector<double> next(count_probability.size() + 1, 0.0);
        for (std::size_t j = 0; j < count_probability.size(); ++j) {
            next[j] += count_probability[j] * (1.0 - fault.probability);
            next[j + 1] += count_probability[j] * fault.probability;
        }
        count_probability = std::move(next);
    }
    double residual = 0.0;
    for (std::size_t j = static_cast<std::size_t>(campaign.max_order) + 1; j < count_probability.size(); ++j)
        residual += count_probability[j];
    return residual;
}

}  // namespace isbs
