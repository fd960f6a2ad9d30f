#include "strata.h"

#include <algorithm>
#include <unordered_map>

namespace isbs {
namespace {

/// Appends every combination of `order` faults from index `first` on, lexicographically.
void enumerate(const Campaign& campaign, std::size_t order, std::size_t first, std::vector<int>& chosen,
               std::vector<Stratum>& strata) {
    if (chosen.size() == order) {
        const std::uint64_t mask = combination_mask(chosen);
        strata.push_back(
            {chosen, combination_probability(campaign, mask), combination_label(campaign, mask), false, mask});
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
    const auto* stratified = campaign.settings_if<StratifiedSettings>();
    if (!stratified) return {Stratum{{}, 1.0, "all", true, 0}};
    std::vector<Stratum> strata;
    std::vector<int> chosen;
    const auto max_order = std::min(static_cast<std::size_t>(stratified->max_order), campaign.faults.size());
    for (std::size_t order = 0; order <= max_order; ++order) enumerate(campaign, order, 0, chosen, strata);
    return strata;
}

namespace {

/// The distribution of the number of faults present among those of `faults` (bit mask
/// over the campaign's faults): entry j is P(exactly j present), built fault by fault
/// (a sum of positive terms: no cancellation).
std::vector<double> count_distribution(const Campaign& campaign, std::uint64_t faults) {
    std::vector<double> count_probability{1.0};
    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        if (!((faults >> i) & 1U)) continue;
        const double p = campaign.faults[i].probability;
        std::vector<double> next(count_probability.size() + 1, 0.0);
        for (std::size_t j = 0; j < count_probability.size(); ++j) {
            next[j] += count_probability[j] * (1.0 - p);
            next[j + 1] += count_probability[j] * p;
        }
        count_probability = std::move(next);
    }
    return count_probability;
}

std::uint64_t all_faults(const Campaign& campaign) {
    return campaign.faults.size() >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << campaign.faults.size()) - 1;
}

}  // namespace

double residual_mass(const Campaign& campaign) { return residual_mass(campaign, all_faults(campaign)); }

double residual_mass(const Campaign& campaign, std::uint64_t relevant) {
    const auto* stratified = campaign.settings_if<StratifiedSettings>();
    if (!stratified) return 0.0;
    // Σ_{a ≥ 1} P(a relevant present) · P(more than max_order − a of the others present).
    relevant &= all_faults(campaign);
    const std::vector<double> relevant_counts = count_distribution(campaign, relevant);
    const std::vector<double> other_counts = count_distribution(campaign, all_faults(campaign) & ~relevant);
    const auto max_order = static_cast<long>(stratified->max_order);
    double residual = 0.0;
    for (std::size_t a = 1; a < relevant_counts.size(); ++a) {
        double others_beyond = 0.0;  // P(more than max_order − a others)
        for (std::size_t b = 0; b < other_counts.size(); ++b)
            if (static_cast<long>(a + b) > max_order) others_beyond += other_counts[b];
        residual += relevant_counts[a] * others_beyond;
    }
    return residual;
}

std::uint64_t combination_mask(const std::vector<int>& faults) {
    std::uint64_t mask = 0;
    for (const int i : faults) mask |= std::uint64_t{1} << i;
    return mask;
}

double combination_probability(const Campaign& campaign, std::uint64_t mask) {
    double probability = 1.0;
    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        const double p = campaign.faults[i].probability;
        probability *= (mask >> i) & 1U ? p : 1.0 - p;
    }
    return probability;
}

std::string combination_label(const Campaign& campaign, std::uint64_t mask) {
    if (mask == 0) return "no-fault";
    std::string label;
    for (std::size_t i = 0; i < campaign.faults.size(); ++i)
        if ((mask >> i) & 1U) label += (label.empty() ? "" : "+") + campaign.faults[i].name;
    return label;
}

std::uint64_t acting_faults(const Campaign& campaign, Configuration configuration) {
    std::uint64_t mask = 0;
    for (std::size_t i = 0; i < campaign.faults.size(); ++i)
        if (fault_acts_in(campaign.faults[i].kind, configuration)) mask |= std::uint64_t{1} << i;
    return mask;
}

std::vector<int> source_strata(const Campaign& campaign, const std::vector<Stratum>& strata,
                               Configuration configuration) {
    std::unordered_map<std::uint64_t, int> index;
    for (std::size_t s = 0; s < strata.size(); ++s) index.emplace(strata[s].mask, static_cast<int>(s));
    const std::uint64_t acting = acting_faults(campaign, configuration);
    std::vector<int> sources;
    sources.reserve(strata.size());
    for (std::size_t s = 0; s < strata.size(); ++s)
        // A subset of an enumerated combination is enumerated too (it has fewer faults).
        sources.push_back(strata[s].sampled_faults ? static_cast<int>(s) : index.at(strata[s].mask & acting));
    return sources;
}

}  // namespace isbs
