#include "subset_statistics.h"

#include <algorithm>
#include <cmath>

namespace isbs {
namespace {

CriterionResult evaluate(const ConfigurationStatistics& stats, const Criterion& criterion) {
    CriterionResult result{.criterion = &criterion, .configuration = stats.configuration};
    if (criterion.metric.info->kind == MetricKind::count) {
        result.value = static_cast<double>(stats.numerical_failures);
        if (criterion.max) result.holds = result.holds && result.value <= *criterion.max;
        if (criterion.min) result.holds = result.holds && result.value >= *criterion.min;
        return result;
    }
    const SubsetEstimate& e = *stats.subset;
    result.value = e.probability;
    result.cov = e.cov;
    if (!e.finished) {
        result.undefined = "unfinished: max_levels reached before the runway length";
        result.holds = false;
        return result;
    }
    const double upper = e.probability * (1.0 + kSubsetCovMargin * e.cov);
    const double lower = e.probability * std::max(0.0, 1.0 - kSubsetCovMargin * e.cov);
    if (criterion.max) result.holds = result.holds && upper <= *criterion.max;
    if (criterion.min) result.holds = result.holds && lower >= *criterion.min;
    result.bound = criterion.max ? upper : lower;
    return result;
}

}  // namespace

double plain_sampling_landings(double probability, double cov) {
    return (1.0 - probability) / (probability * cov * cov);
}

CampaignStatistics subset_campaign_statistics(const Campaign& campaign, const std::vector<SubsetOutcome>& outcomes) {
    CampaignStatistics result;
    for (const SubsetOutcome& outcome : outcomes) {
        ConfigurationStatistics c;
        c.configuration = outcome.configuration;
        c.subset = subset_estimate(outcome.run);
        c.runs = c.subset->evaluations;
        c.numerical_failures = outcome.numerical_failures;
        result.configurations.push_back(std::move(c));
    }
    for (const Criterion& criterion : campaign.criteria)
        for (const ConfigurationStatistics& c : result.configurations) {
            if (criterion.configuration && *criterion.configuration != c.configuration) continue;
            result.criteria.push_back(evaluate(c, criterion));
            result.all_criteria_hold = result.all_criteria_hold && result.criteria.back().holds;
        }
    return result;
}

}  // namespace isbs
