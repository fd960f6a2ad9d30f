#include "campaign_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "engine.h"
#include "quantiles.h"
#include "campaign_rows.h"

namespace isbs {
namespace {

bool is_overrun_row(const Row& row) { return row.overrun; }
bool any_row(const Row&) { return true; }
bool no_fault_row(const Row& row) { return row.fault_mask == 0; }
bool faulty_row(const Row& row) { return row.fault_mask != 0; }

DistributionSummary summarise(std::vector<std::pair<double, double>> value_weight, bool equal_weights) {
    DistributionSummary s;
    value_weight.erase(std::remove_if(value_weight.begin(), value_weight.end(),
                                      [](const auto& vw) { return std::isnan(vw.first) || !(vw.second > 0); }),
                       value_weight.end());
    s.n = static_cast<long>(value_weight.size());
    if (value_weight.empty()) return s;
    std::vector<double> in_order, weights;
    for (const auto& [v, w] : value_weight) {
        in_order.push_back(v);
        weights.push_back(w);
    }
    const Moments m = equal_weights ? moments_in_order(in_order) : weighted_moments(in_order, weights);
    s.mean = m.mean;
    s.sd = m.sd;
    std::stable_sort(value_weight.begin(), value_weight.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<double> sorted, sorted_weights;
    for (const auto& [v, w] : value_weight) {
        sorted.push_back(v);
        sorted_weights.push_back(w);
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

double metric_statistic(const DistributionSummary& s, std::string_view stat) {
    if (stat == "mean") return s.mean;
    if (stat == "sd") return s.sd;
    if (stat == "p50") return s.p50;
    if (stat == "p90") return s.p90;
    if (stat == "p95") return s.p95;
    if (stat == "p99") return s.p99;
    if (stat == "p999") return s.p999;
    if (stat == "min") return s.min;
    return s.max;
}

CriterionResult evaluate(const Campaign& campaign, const std::vector<Stratum>& strata, const Rows& rows,
                         double residual, const ConfigurationStatistics& stats,
                         const Criterion& criterion) {
    CriterionResult result{&criterion, stats.configuration, 0.0, std::nullopt, true};
    const std::string& m = criterion.metric;
    const bool no_fault = criterion.stratum == "no-fault";
    const double per = criterion.per == CriterionPer::flight_hour ? 1.0 / campaign.flight_hours : 1.0;
    if (m.ends_with("_probability")) {
        const auto select = [&](const Row& row) {
            if (m == "failure_overrun_probability") return row.fault_mask != 0;
            if (m == "performance_overrun_probability" || no_fault) return row.fault_mask == 0;
            return true;
        };
        const bool add_residual = m != "performance_overrun_probability" && !no_fault;
        const ProbabilityEstimate e = event_probability(campaign, strata, rows, criterion.confidence, residual,
                                                        is_overrun_row, select, add_residual);
        result.value = e.probability * per;
        // A maximum holds when the whole interval is below it; a minimum when it is above.
        if (criterion.max) result.holds = result.holds && e.ci_high * per <= *criterion.max;
        if (criterion.min) result.holds = result.holds && e.ci_low * per >= *criterion.min;
        result.bound = criterion.max ? e.ci_high * per : e.ci_low * per;
        return result;
    }
    if (m == "numerical_failures") {
        result.value = static_cast<double>(stats.numerical_failures);
    } else {
        const bool distance = m.starts_with("stop_distance_");
        const std::string_view prefix = distance ? "stop_distance_" : "brake_pressure_";
        const std::string_view stat =
            std::string_view(m).substr(prefix.size(), m.size() - prefix.size() - (distance ? 2 : 3));
        const DistributionSummary& s = distance ? (no_fault ? stats.no_fault_stop_distance_m : stats.stop_distance_m)
                                                : (no_fault ? stats.no_fault_brake_pressure_median_pa
                                                            : stats.brake_pressure_median_pa);
        result.value = metric_statistic(s, stat);
    }
    if (criterion.max) result.holds = result.holds && result.value <= *criterion.max;
    if (criterion.min) result.holds = result.holds && result.value >= *criterion.min;
    return result;
}

ConfigurationStatistics configuration_statistics(const Campaign& campaign, const std::vector<Stratum>& strata,
                                                 const Rows& rows, long runs_done, double residual,
                                                 Configuration configuration) {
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
    const bool equal_weights = campaign.mode == CampaignMode::monte_carlo;
    std::vector<std::pair<double, double>> distance, pressure, distance_nf, pressure_nf;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        distance.emplace_back(rows[i].stop_distance_m, weights[i]);
        pressure.emplace_back(rows[i].brake_pressure_median_pa, weights[i]);
        if (rows[i].fault_mask == 0) {
            distance_nf.emplace_back(rows[i].stop_distance_m, weights[i]);
            pressure_nf.emplace_back(rows[i].brake_pressure_median_pa, weights[i]);
        }
    }
    s.stop_distance_m = summarise(distance, equal_weights);
    s.brake_pressure_median_pa = summarise(pressure, equal_weights);
    s.no_fault_stop_distance_m = summarise(distance_nf, equal_weights);
    s.no_fault_brake_pressure_median_pa = summarise(pressure_nf, equal_weights);

    const double conf = campaign.confidence;
    s.overrun = event_probability(campaign, strata, rows, conf, residual, is_overrun_row, any_row, true);
    s.performance_overrun = event_probability(campaign, strata, rows, conf, residual, is_overrun_row, no_fault_row, false);
    s.failure_overrun = event_probability(campaign, strata, rows, conf, residual, is_overrun_row, faulty_row, true);

    for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
        FaultBreakdown f;
        f.fault = campaign.faults[i].name;
        for (const Row& row : rows)
            if ((row.fault_mask >> i) & 1U) {
                ++f.runs_with;
                f.overruns += row.overrun ? 1 : 0;
            }
        const Interval ci = clopper_pearson(f.overruns, f.runs_with, conf);
        f.conditional = {f.runs_with > 0 ? static_cast<double>(f.overruns) / static_cast<double>(f.runs_with) : 0.0,
                         ci.low, ci.high, conf, f.overruns, f.runs_with, "Clopper-Pearson", std::nullopt, std::nullopt};
        s.faults.push_back(f);
    }
    s.fault_free_distance_m =
        s.no_fault_stop_distance_m.n > 0 ? s.no_fault_stop_distance_m.p50 : s.stop_distance_m.p50;
    s.exceedance = exceedance_curve(campaign, strata, rows, residual, 60);
    s.hazards = hazard_classification(campaign, strata, rows, residual, s.fault_free_distance_m);
    s.single_failures = single_failure_checks(campaign, rows, s.fault_free_distance_m);
    if (campaign.mode == CampaignMode::stratified) {
        for (std::size_t k = 0; k < strata.size(); ++k) {
            StratumSummary st{strata[k].label, strata[k].weight, 0, 0, {}};
            for (const Row& row : rows)
                if (row.stratum == static_cast<int>(k)) {
                    ++st.runs;
                    st.overruns += row.overrun ? 1 : 0;
                }
            const Interval ci = clopper_pearson(st.overruns, st.runs, conf);
            st.conditional = {st.runs > 0 ? static_cast<double>(st.overruns) / static_cast<double>(st.runs) : 0.0,
                              ci.low, ci.high, conf, st.overruns, st.runs, "Clopper-Pearson", std::nullopt,
                              std::nullopt};
            s.strata.push_back(st);
        }
    }
    return s;
}

}  // namespace

CampaignStatistics campaign_statistics(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done) {
    CampaignStatistics result;
    result.runs_done = runs_done;
    const std::vector<Stratum> strata = campaign_strata(campaign);
    result.residual_mass = residual_mass(campaign);
    const std::vector<Rows> rows = read_rows(campaign, checkpoint, runs_done);
    for (std::size_t c = 0; c < campaign.configurations.size(); ++c)
        result.configurations.push_back(configuration_statistics(campaign, strata, rows[c], runs_done,
                                                                 result.residual_mass, campaign.configurations[c]));

    for (std::size_t a = 0; a < rows.size(); ++a)
        for (std::size_t b = a + 1; b < rows.size(); ++b) {
            PairedComparison p;
            p.a = campaign.configurations[a];
            p.b = campaign.configurations[b];
            std::vector<double> da, db;
            for (std::size_t i = 0; i < rows[a].size(); ++i) {
                da.push_back(rows[a][i].stop_distance_m);
                db.push_back(rows[b][i].stop_distance_m);
                p.only_a_overruns += rows[a][i].overrun && !rows[b][i].overrun ? 1 : 0;
                p.only_b_overruns += rows[b][i].overrun && !rows[a][i].overrun ? 1 : 0;
            }
            p.stop_distance_difference_m = paired_mean_difference(da, db, campaign.confidence);
            p.mcnemar_p = mcnemar_exact_p(p.only_a_overruns, p.only_b_overruns);
            result.comparisons.push_back(p);
        }

    for (const Criterion& criterion : campaign.criteria)
        for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
            if (criterion.configuration && *criterion.configuration != campaign.configurations[c]) continue;
            result.criteria.push_back(evaluate(campaign, strata, rows[c], result.residual_mass,
                                               result.configurations[c], criterion));
            result.all_criteria_hold = result.all_criteria_hold && result.criteria.back().holds;
        }
    return result;
}

double overrun_half_width(const Campaign& campaign, const Checkpoint& checkpoint, long runs_done) {
    const CampaignStatistics s = campaign_statistics(campaign, checkpoint, runs_done);
    double widest = 0.0;
    for (const auto& c : s.configurations) widest = std::max(widest, 0.5 * (c.overrun.ci_high - c.overrun.ci_low));
    return widest;
}

}  // namespace isbs
