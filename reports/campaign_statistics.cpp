#include "campaign_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <span>

#include "engine.h"
#include "paired_difference.h"
#include "quantiles.h"
#include "sample_design.h"
#include "campaign_rows.h"

namespace isbs {
namespace {

bool is_overrun_row(const Row& row) { return row.overrun; }
bool is_attributable_overrun(const Row& row) { return row.attribution == Attribution::overrun; }

/// One value of a distribution: its statistical weight and whether it is censored.
struct Value {
    double value;
    double weight;
    bool censored;
};

DistributionSummary summarise(std::vector<Value> values, bool equal_weights) {
    DistributionSummary s;
    values.erase(std::remove_if(values.begin(), values.end(),
                                [](const Value& v) { return std::isnan(v.value) || !(v.weight > 0); }),
                 values.end());
    s.n = static_cast<long>(values.size());
    if (values.empty()) return s;
    std::vector<double> in_order, weights;
    for (const Value& v : values) {
        in_order.push_back(v.value);
        weights.push_back(v.weight);
        if (!v.censored) continue;
        ++s.censored;
        s.censored_from = std::min(s.censored_from, v.value);
    }
    const Moments m = equal_weights ? moments_in_order(in_order) : weighted_moments(in_order, weights);
    s.mean = m.mean;
    s.sd = m.sd;
    std::stable_sort(values.begin(), values.end(), [](const Value& a, const Value& b) { return a.value < b.value; });
    std::vector<double> sorted, sorted_weights;
    for (const Value& v : values) {
        sorted.push_back(v.value);
        sorted_weights.push_back(v.weight);
    }
    const auto quantile = [&](double q) {
        return equal_weights ? exact_quantile(sorted, q) : weighted_quantile(sorted, sorted_weights, q);
    };
    s.p50 = quantile(0.5);
    s.p90 = quantile(0.9);
    s.p95 = quantile(0.95);
    s.p99 = quantile(0.99);
    s.p999 = quantile(0.999);
    s.max = sorted.back();
    s.min = sorted.front();
    return s;
}

double metric_statistic(const DistributionSummary& s, MetricStatistic statistic) {
    switch (statistic) {
        case MetricStatistic::mean: return s.mean;
        case MetricStatistic::sd: return s.sd;
        case MetricStatistic::p50: return s.p50;
        case MetricStatistic::p90: return s.p90;
        case MetricStatistic::p95: return s.p95;
        case MetricStatistic::p99: return s.p99;
        case MetricStatistic::p999: return s.p999;
        case MetricStatistic::max: return s.max;
        case MetricStatistic::min: return s.min;
    }
    return std::nan("");  // unreachable: every statistic is handled above
}

/// The fault combinations a probability metric counts its event in.
CombinationScope metric_scope(const Campaign& campaign, MetricScope scope, bool no_fault, Configuration configuration) {
    switch (scope) {
        case MetricScope::acting: return acting_combinations(campaign, configuration);
        case MetricScope::faulty: return faulty_combinations();
        case MetricScope::no_fault: return no_fault_combination();
        case MetricScope::every: return no_fault ? no_fault_combination() : every_combination();
    }
    return every_combination();  // unreachable: every scope is handled above
}

RowPredicate metric_event(MetricEvent event) {
    switch (event) {
        case MetricEvent::overrun: return is_overrun_row;
        case MetricEvent::attributable_overrun: return is_attributable_overrun;
    }
    return is_overrun_row;  // unreachable: every event is handled above
}

/// The summary of a distribution metric's per-run value (of the no-fault stratum's runs, or of all).
const DistributionSummary& metric_distribution(const ConfigurationStatistics& stats, MetricValue value, bool no_fault) {
    switch (value) {
        case MetricValue::stop_distance_m: return no_fault ? stats.no_fault_stop_distance_m : stats.stop_distance_m;
        case MetricValue::brake_pressure_median_pa:
            return no_fault ? stats.no_fault_brake_pressure_median_pa : stats.brake_pressure_median_pa;
    }
    return stats.stop_distance_m;  // unreachable: every value is handled above
}

/// A Sobol' index criterion: a maximum holds when the index's whole interval is below it, a minimum when above.
CriterionResult evaluate_index(const Campaign& campaign, const ConfigurationStatistics& stats, const Criterion& criterion,
                               CriterionResult result) {
    const auto output = std::find_if(stats.sensitivity.begin(), stats.sensitivity.end(),
                                     [&](const OutputSensitivity& o) { return o.output == criterion.output; });
    const std::vector<std::string> labels = uncertain_draw_labels(campaign);
    const auto input = static_cast<std::size_t>(std::find(labels.begin(), labels.end(), criterion.input) - labels.begin());
    if (output == stats.sensitivity.end() || !output->undefined.empty() || input >= output->indices.size()) {
        result.undefined = output == stats.sensitivity.end() ? "no sensitivity analysis" : output->undefined;
        result.value = std::nan("");
        result.holds = false;
        return result;
    }
    const SobolIndexEstimate& e = output->indices[input];
    const bool first = criterion.metric.info->index == MetricIndex::first;
    result.value = first ? e.first : e.total;
    const Interval ci = first ? e.first_ci : e.total_ci;
    if (criterion.max) result.holds = result.holds && ci.high <= *criterion.max;
    if (criterion.min) result.holds = result.holds && ci.low >= *criterion.min;
    result.bound = criterion.max ? ci.high : ci.low;
    if (std::isnan(result.value)) {
        result.undefined = "the index is undefined (the output does not vary in every block)";
        result.holds = false;
    }
    return result;
}

CriterionResult evaluate(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                         const ConfigurationStatistics& stats,
                         const Criterion& criterion) {
    CriterionResult result{.criterion = &criterion, .configuration = stats.configuration};
    const Metric& m = criterion.metric;
    const bool no_fault = criterion.stratum == CriterionStratum::no_fault;
    const double per = criterion.per == CriterionPer::flight_hour ? 1.0 / campaign.flight_hours : 1.0;
    if (m.is_probability()) {
        const CombinationScope scope = metric_scope(campaign, m.info->scope, no_fault, stats.configuration);
        const ProbabilityEstimate e =
            event_probability(campaign, strata, rows, criterion.confidence, metric_event(m.info->event), scope);
        result.value = e.probability * per;
        // A maximum holds when the whole interval is below it; a minimum when it is above.
        if (criterion.max) result.holds = result.holds && e.ci_high * per <= *criterion.max;
        if (criterion.min) result.holds = result.holds && e.ci_low * per >= *criterion.min;
        result.bound = criterion.max ? e.ci_high * per : e.ci_low * per;
        return result;
    }
    if (m.is_sobol_index()) return evaluate_index(campaign, stats, criterion, result);
    if (m.info->kind == MetricKind::count) {
        result.value = static_cast<double>(stats.numerical_failures);
    } else {
        const DistributionSummary& s = metric_distribution(stats, m.info->value, no_fault);
        result.value = metric_statistic(s, *m.statistic);
        // A statistic over no run, or one the runs cannot define, fails: it never passes as 0.
        if (s.n == 0) result.undefined = "no runs in " + (no_fault ? std::string("stratum no-fault") : "the campaign");
        else if (std::isnan(result.value)) result.undefined = "undefined over " + std::to_string(s.n) + " run(s)";
        if (!result.undefined.empty()) {
            result.value = std::nan("");
            result.holds = false;
            return result;
        }
    }
    if (criterion.max) result.holds = result.holds && result.value <= *criterion.max;
    if (criterion.min) result.holds = result.holds && result.value >= *criterion.min;
    return result;
}

/// k of n with its Clopper–Pearson interval (a conditional probability over some runs).
ProbabilityEstimate conditional_estimate(long events, long trials, double confidence) {
    const Interval ci = clopper_pearson(events, trials, confidence);
    return {trials > 0 ? static_cast<double>(events) / static_cast<double>(trials) : 0.0,
            ci.low, ci.high, confidence, events, trials, "Clopper-Pearson", std::nullopt, std::nullopt};
}

ConfigurationStatistics configuration_statistics(const Campaign& campaign, const std::vector<Stratum>& strata,
                                                 const Rows& rows, long runs_done, Configuration configuration) {
    ConfigurationStatistics s;
    s.configuration = configuration;
    s.runs = static_cast<long>(rows.size());
    for (const Row& row : rows) {
        s.stopped += row.status == LandingStatus::ok ? 1 : 0;
        s.not_stopped += row.status == LandingStatus::not_stopped ? 1 : 0;
        s.overrun_terminated += row.status == LandingStatus::overrun ? 1 : 0;
        if (row.status == LandingStatus::numerical_failure) {
            ++s.numerical_failures;
            if (s.numerical_failure_runs.size() < 100) s.numerical_failure_runs.push_back(row.run);
        }
    }
    const std::vector<double> weights = row_weights(campaign, strata, rows, runs_done);
    const bool equal_weights = campaign.plain_sampling();
    std::vector<Value> distance, pressure, distance_nf, pressure_nf;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& row = rows[i];
        distance.push_back({row.stop_distance_m, weights[i], row.censored});
        pressure.push_back({row.brake_pressure_median_pa, weights[i], false});
        if (row.fault_mask == 0) {
            distance_nf.push_back(distance.back());
            pressure_nf.push_back(pressure.back());
        }
        switch (row.twin_source) {
            case TwinSource::self: ++s.twins.self; break;
            case TwinSource::no_fault_stratum: ++s.twins.no_fault_stratum; break;
            case TwinSource::simulated: ++s.twins.simulated; break;
            case TwinSource::not_needed: ++s.twins.not_needed; break;
        }
        s.twins.simulated_steps += row.twin_integrator_steps;
        s.twins.run_steps += row.integrator_steps;
    }
    s.stop_distance_m = summarise(distance, equal_weights);
    s.brake_pressure_median_pa = summarise(pressure, equal_weights);
    s.no_fault_stop_distance_m = summarise(distance_nf, equal_weights);
    s.no_fault_brake_pressure_median_pa = summarise(pressure_nf, equal_weights);

    const double conf = campaign.confidence;
    s.overrun = event_probability(campaign, strata, rows, conf, is_overrun_row, every_combination());
    s.performance_overrun = event_probability(campaign, strata, rows, conf, is_overrun_row, no_fault_combination());
    s.failure_overrun = event_probability(campaign, strata, rows, conf, is_attributable_overrun,
                                          acting_combinations(campaign, configuration));
    s.overrun_with_faults = event_probability(campaign, strata, rows, conf, is_overrun_row, faulty_combinations());
    s.cut_sets = failure_cut_sets(campaign, strata, rows, configuration);

    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        FaultBreakdown f;
        f.fault = campaign.faults[i].name;
        f.acts = fault_acts_in(campaign.faults[i].kind, configuration);
        for (const Row& row : rows)
            if ((row.fault_mask >> i) & 1U) {
                ++f.runs_with;
                f.overruns += row.overrun ? 1 : 0;
                f.attributable_overruns += is_attributable_overrun(row) ? 1 : 0;
            }
        f.conditional = conditional_estimate(f.overruns, f.runs_with, conf);
        f.attributable_conditional = conditional_estimate(f.attributable_overruns, f.runs_with, conf);
        s.faults.push_back(f);
    }
    s.fault_free_distance_m =
        s.no_fault_stop_distance_m.n > 0 ? s.no_fault_stop_distance_m.p50 : s.stop_distance_m.p50;
    s.exceedance = exceedance_curve(campaign, strata, rows, 60);
    s.hazards = hazard_classification(campaign, strata, rows, configuration);
    s.single_failures = single_failure_checks(campaign, rows, s.fault_free_distance_m);
    if (campaign.in_mode<StratifiedSettings>()) {
        const std::vector<int> sources = source_strata(campaign, strata, configuration);
        for (std::size_t k = 0; k < strata.size(); ++k) {
            StratumSummary st{strata[k].label, strata[k].weight, 0, 0, 0, {}, {}, ""};
            for (const Row& row : rows)
                if (row.stratum == static_cast<int>(k)) {
                    ++st.runs;
                    st.overruns += row.overrun ? 1 : 0;
                    st.attributable_overruns += is_attributable_overrun(row) ? 1 : 0;
                }
            st.conditional = conditional_estimate(st.overruns, st.runs, conf);
            const auto source = static_cast<std::size_t>(sources[k]);
            if (source != k) st.landings_of = strata[source].label;
            if (st.inert() || k == 0) {
                st.attributable_conditional = {0, 0, 0, conf, 0, st.runs, "structural zero: no fault of the combination acts here",
                                               std::nullopt, std::nullopt};
            } else {
                st.attributable_conditional = conditional_estimate(st.attributable_overruns, st.runs, conf);
            }
            s.strata.push_back(st);
        }
    }
    return s;
}

}  // namespace

CampaignStatistics campaign_statistics(const Campaign& campaign, const std::vector<Rows>& rows, long runs_done) {
    CampaignStatistics result;
    result.runs_done = runs_done;
    const std::vector<Stratum> strata = campaign_strata(campaign);
    result.residual_mass = residual_mass(campaign);
    // Sensitivity mode: the statistics and comparisons are over blocks A and B, its 2N independent runs.
    const auto* sensitivity = campaign.settings_if<SensitivitySettings>();
    const auto independent = [&](const Rows& r) {
        const auto blocks_ab = sensitivity ? static_cast<std::size_t>(2 * sensitivity->base_samples) : r.size();
        const auto n = std::min(r.size(), blocks_ab);
        return std::span<const Row>(r).first(n);
    };
    for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
        if (!sensitivity) {
            result.configurations.push_back(
                configuration_statistics(campaign, strata, rows[c], runs_done, campaign.configurations[c]));
            continue;
        }
        const std::span<const Row> blocks = independent(rows[c]);
        result.configurations.push_back(configuration_statistics(campaign, strata, Rows(blocks.begin(), blocks.end()),
                                                                 runs_done, campaign.configurations[c]));
        result.configurations.back().sensitivity = sensitivity_analysis(campaign, rows[c], runs_done);
    }

    for (std::size_t a = 0; a < rows.size(); ++a)
        for (std::size_t b = a + 1; b < rows.size(); ++b) {
            PairedComparison p;
            p.a = campaign.configurations[a];
            p.b = campaign.configurations[b];
            const std::span<const Row> rows_a = independent(rows[a]), rows_b = independent(rows[b]);
            for (std::size_t i = 0; i < rows_a.size(); ++i) {
                p.only_a_overruns += rows_a[i].overrun && !rows_b[i].overrun ? 1 : 0;
                p.only_b_overruns += rows_b[i].overrun && !rows_a[i].overrun ? 1 : 0;
            }
            p.stop_distance_difference_m = paired_stop_distance_difference(campaign, strata, rows_a, rows_b);
            p.strata = stratum_stop_distance_differences(campaign, strata, rows_a, rows_b);
            p.mcnemar_p = mcnemar_exact_p(p.only_a_overruns, p.only_b_overruns);
            result.comparisons.push_back(p);
        }

    for (const Criterion& criterion : campaign.criteria)
        for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
            if (criterion.configuration && *criterion.configuration != campaign.configurations[c]) continue;
            result.criteria.push_back(evaluate(campaign, strata, rows[c], result.configurations[c], criterion));
            result.all_criteria_hold = result.all_criteria_hold && result.criteria.back().holds;
        }
    return result;
}

OverrunHalfWidth::OverrunHalfWidth(const Campaign& campaign) : campaign_(campaign), strata_(campaign_strata(campaign)) {
    for (std::size_t c = 0; c < campaign.configurations.size(); ++c)
        tallies_.emplace_back(campaign, strata_, is_overrun_row, every_combination());
}

double OverrunHalfWidth::after(const RecordStore& store, long runs_done) {
    const std::vector<Rows> block = read_rows(campaign_, store, units_read_, runs_done);
    units_read_ = runs_done;
    double widest = 0.0;
    for (std::size_t c = 0; c < tallies_.size(); ++c) {
        tallies_[c].add(block[c]);
        const ProbabilityEstimate overrun = tallies_[c].estimate(campaign_.confidence);
        widest = std::max(widest, 0.5 * (overrun.ci_high - overrun.ci_low));
    }
    return widest;
}

}  // namespace isbs
