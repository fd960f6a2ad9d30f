#include "summary_json.h"

#include <string_view>
#include <utility>

#include "configurations.h"
#include "sample_design.h"
#include "subset_statistics.h"
#include "text.h"

namespace isbs {
namespace {

using Json = nlohmann::ordered_json;

/// The statistics, then `censored_runs` and, per statistic, whether it is only a lower
/// bound because censored runs (no stop) reach it.
Json distribution_json(const DistributionSummary& s) {
    const std::pair<const char*, double> statistics[] = {{"mean", s.mean}, {"sd", s.sd},     {"p50", s.p50},
                                                         {"p90", s.p90},   {"p95", s.p95},   {"p99", s.p99},
                                                         {"p999", s.p999}, {"max", s.max},   {"min", s.min}};
    Json j{{"n", s.n}};
    Json censored = Json::object();
    for (const auto& [name, value] : statistics) {
        j[name] = value;
        const bool moment = std::string_view(name) == "mean" || std::string_view(name) == "sd";
        censored[name] = s.n > 0 && (moment ? s.moments_censored() : s.is_censored(value));
    }
    j["censored_runs"] = s.censored;
    j["censored"] = censored;
    return j;
}

Json probability_json(const ProbabilityEstimate& e) {
    Json j{{"probability", e.probability}, {"ci_low", e.ci_low},     {"ci_high", e.ci_high},
           {"confidence", e.confidence},   {"events", e.events},     {"trials", e.trials},
           {"method", e.method}};
    if (e.weighted_estimate) j["weighted_estimate"] = *e.weighted_estimate;
    if (e.effective_sample_size) j["effective_sample_size"] = *e.effective_sample_size;
    return j;
}

std::string id(Configuration c) { return std::string(configuration_info(c).id); }

Json interval_json(const Interval& ci) { return Json::array({ci.low, ci.high}); }

/// sensitivity.<output>.<input> = {first, first_ci, total, total_ci}; an output without
/// indices is {"undefined": why}.
Json sensitivity_json(const std::vector<OutputSensitivity>& outputs, const std::vector<std::string>& inputs) {
    Json j = Json::object();
    for (const OutputSensitivity& o : outputs) {
        Json per_input = Json::object();
        if (!o.undefined.empty()) per_input["undefined"] = o.undefined;
        for (std::size_t i = 0; i < o.indices.size(); ++i) {
            const SobolIndexEstimate& e = o.indices[i];
            per_input[inputs[i]] = {{"first", e.first}, {"first_ci", interval_json(e.first_ci)},
                                    {"total", e.total}, {"total_ci", interval_json(e.total_ci)}};
        }
        j[o.output] = per_input;
    }
    return j;
}

/// configurations.<c>.subset: the estimate, its CoV, the levels and what it cost.
Json subset_json(const SubsetEstimate& e, long numerical_failures) {
    return {{"probability", e.probability},
            {"cov", e.cov},
            {"levels", e.level_probabilities.size()},
            {"thresholds_m", e.thresholds},
            {"landings", e.evaluations},
            {"level_probabilities", e.level_probabilities},
            {"level_covs", e.level_covs},
            {"finished", e.finished},
            {"numerical_failures", numerical_failures},
            {"plain_sampling_landings_for_same_cov", plain_sampling_landings(e.probability, e.cov)},
            {"meaning", "P(stop distance > runway, no fault): an estimate with an estimated coefficient of variation "
                        "(neglecting the correlation between levels: a lower bound on the true CoV), not a confidence "
                        "bound"}};
}

}  // namespace

Json summary_json(const Campaign& campaign, const CampaignStatistics& s, const Provenance& provenance) {
    Json j;
    j["schema"] = "isbs.summary/1";
    Json configurations = Json::array();
    for (const Configuration c : campaign.configurations) configurations.push_back(id(c));
    j["campaign"] = {{"name", campaign.name},
                     {"file", campaign.file},
                     {"file_hash", campaign.file_hash},
                     {"scenario", campaign.scenario.name},
                     {"seed", campaign.seed},
                     {"mode", std::string(mode_name(campaign.mode()))},
                     {"runs", campaign.runs},
                     {"runs_done", s.runs_done},
                     {"configurations", configurations},
                     {"runway_length_m", campaign.runway_length_m},
                     {"flight_hours_per_landing", campaign.flight_hours},
                     {"major_factor", campaign.major_factor},
                     {"confidence", campaign.confidence}};
    if (const auto* stratified = campaign.settings_if<StratifiedSettings>()) {
        j["campaign"]["max_order"] = stratified->max_order;
        j["campaign"]["residual_mass"] = s.residual_mass;
    }
    if (const auto* importance = campaign.settings_if<ImportanceSettings>()) j["campaign"]["bias"] = importance->bias;
    if (campaign.replicated_design()) {  // absent: the random design
        j["campaign"]["design"] = std::string(design_name(campaign.settings<MonteCarloSettings>().design));
        j["campaign"]["replicates"] = campaign.replicates();
    }
    const std::vector<std::string> uncertain = uncertain_draw_labels(campaign);
    if (const auto* sensitivity = campaign.settings_if<SensitivitySettings>())
        j["campaign"]["sensitivity"] = {
            {"base_samples", sensitivity->base_samples},
            {"inputs", uncertain},
            {"bootstrap_resamples", sensitivity->bootstrap_resamples},
            {"estimators", "first order: Martinez (correlation of f(B) and f(A_B^i)); total: Jansen"},
            {"statistics_over", "blocks A and B (2N independent runs); the A_B^i runs repeat their inputs"}};
    if (const auto* subset = campaign.settings_if<SubsetSettings>())
        j["campaign"]["subset"] = {{"samples_per_level", subset->samples_per_level},
                                   {"level_probability", subset->level_probability},
                                   {"max_levels", subset->max_levels},
                                   {"proposal_half_width", subset->proposal_half_width}};
    j["provenance"] = {{"version", provenance.version},         {"git_commit", provenance.git_commit},
                       {"compiler", provenance.compiler},       {"host", provenance.host},
                       {"started_utc", provenance.started_utc}, {"threads", provenance.threads},
                       {"wall_time_s", provenance.wall_time_s}, {"stopped_early", provenance.stopped_early}};
    if (provenance.shards > 0) {
        j["provenance"]["shards"] = provenance.shards;
        j["provenance"]["shards_wall_time_s"] =
            provenance.shards_wall_time_s ? Json(*provenance.shards_wall_time_s) : Json(nullptr);
    }

    Json per_configuration = Json::object();
    for (const ConfigurationStatistics& c : s.configurations) {
        Json cj;
        cj["runs"] = c.runs;
        if (c.subset) {
            cj["numerical_failures"] = c.numerical_failures;
            cj["subset"] = subset_json(*c.subset, c.numerical_failures);
            per_configuration[id(c.configuration)] = cj;
            continue;
        }
        cj["stopped"] = c.stopped;
        cj["not_stopped"] = c.not_stopped;
        cj["overrun_terminated"] = c.overrun_terminated;
        cj["numerical_failures"] = c.numerical_failures;
        cj["numerical_failure_runs"] = c.numerical_failure_runs;
        cj["stop_distance_m"] = distribution_json(c.stop_distance_m);
        cj["brake_pressure_median_pa"] = distribution_json(c.brake_pressure_median_pa);
        cj["no_fault_stop_distance_m"] = distribution_json(c.no_fault_stop_distance_m);
        cj["overrun"] = probability_json(c.overrun);
        cj["performance_overrun"] = probability_json(c.performance_overrun);
        cj["failure_overrun"] = probability_json(c.failure_overrun);
        cj["failure_overrun"]["meaning"] = "attributable: the run overran and its fault-free twin did not";
        cj["overrun_with_faults"] = probability_json(c.overrun_with_faults);
        cj["twins"] = {{"self", c.twins.self},
                       {"no_fault_stratum", c.twins.no_fault_stratum},
                       {"simulated", c.twins.simulated},
                       {"not_needed", c.twins.not_needed},
                       {"simulated_integrator_steps", c.twins.simulated_steps},
                       {"run_integrator_steps", c.twins.run_steps}};
        Json cut_sets = Json::array();
        for (long k = 0; k < c.cut_sets.cut_set_count; ++k) {
            const CutSet& cut = c.cut_sets.combinations[static_cast<std::size_t>(k)];
            cut_sets.push_back({{"combination", cut.label},
                                {"probability", cut.weight},
                                {"runs", cut.trials},
                                {"attributable_overruns", cut.events},
                                {"conditional", probability_json(cut.conditional)},
                                {"contribution", cut.contribution},
                                {"cumulative_share", cut.cumulative_share},
                                {"minimal", cut.minimal}});
        }
        cj["cut_sets"] = cut_sets;
        cj["cut_sets_total"] = {{"estimate", c.cut_sets.estimate},
                                {"upper", c.cut_sets.upper},
                                {"unsampled_mass", c.cut_sets.unsampled_mass},
                                {"method", c.cut_sets.method}};
        Json faults = Json::array();
        for (const FaultBreakdown& f : c.faults)
            faults.push_back({{"fault", f.fault},
                              {"acts_in_configuration", f.acts},
                              {"runs_with", f.runs_with},
                              {"overruns", f.overruns},
                              {"attributable_overruns", f.attributable_overruns},
                              {"conditional_overrun", probability_json(f.conditional)},
                              {"conditional_attributable_overrun", probability_json(f.attributable_conditional)}});
        cj["faults"] = faults;
        if (!c.strata.empty()) {
            Json strata = Json::array();
            for (const StratumSummary& st : c.strata)
                strata.push_back({{"stratum", st.label},
                                  {"probability", st.weight},
                                  {"runs", st.runs},
                                  {"overruns", st.overruns},
                                  {"attributable_overruns", st.attributable_overruns},
                                  {"conditional_overrun", probability_json(st.conditional)},
                                  {"conditional_attributable_overrun", probability_json(st.attributable_conditional)},
                                  {"landings", st.landings_of.empty() ? "simulated"
                                               : st.inert()           ? "inert in this configuration (no-fault landings)"
                                                                      : "those of " + st.landings_of +
                                                                            " (the other faults are inert here)"}});
            cj["strata"] = strata;
        }
        cj["fault_free_stop_distance_m"] = c.fault_free_distance_m;
        Json hazards = Json::array();
        for (const HazardClass& h : c.hazards)
            hazards.push_back({{"class", h.name},
                               {"outcome", h.outcome},
                               {"per_landing", probability_json(h.per_landing)},
                               {"per_flight_hour", h.per_flight_hour},
                               {"upper_per_flight_hour", h.upper_per_flight_hour},
                               {"band_per_flight_hour", h.band_per_flight_hour},
                               {"holds", h.holds}});
        cj["hazards"] = hazards;
        Json singles = Json::array();
        for (const SingleFailureCheck& f : c.single_failures)
            singles.push_back({{"fault", f.fault},
                               {"runs", f.runs},
                               {"worst_stop_distance_m", f.worst_stop_distance_m},
                               {"reference_m", f.reference_m},
                               {"worst_ratio", f.worst_ratio},
                               {"worst_censored", f.worst_censored},
                               {"holds", f.holds},
                               {"method", f.method}});
        cj["single_failures"] = singles;
        Json exceedance = Json::array();
        for (const ExceedancePoint& p : c.exceedance)
            exceedance.push_back({{"distance_m", p.distance_m},
                                  {"probability", p.exceedance.probability},
                                  {"ci_low", p.exceedance.ci_low},
                                  {"ci_high", p.exceedance.ci_high}});
        cj["stop_distance_exceedance"] = exceedance;
        if (campaign.in_mode<SensitivitySettings>()) {
            cj["sensitivity"] = sensitivity_json(c.sensitivity, uncertain);
            Json variance = Json::object();
            for (const OutputSensitivity& o : c.sensitivity) variance[o.output] = o.variance;
            cj["sensitivity_output_variance"] = variance;
        }
        per_configuration[id(c.configuration)] = cj;
    }
    j["configurations"] = per_configuration;

    Json comparisons = Json::array();
    const auto difference = [](const MeanInterval& d) {
        return Json{{"mean", d.mean}, {"ci_low", d.low}, {"ci_high", d.high}, {"pairs", d.n}};
    };
    for (const PairedComparison& p : s.comparisons) {
        comparisons.push_back({{"a", id(p.a)},
                               {"b", id(p.b)},
                               {"stop_distance_difference_m", difference(p.stop_distance_difference_m)},
                               {"only_a_overruns", p.only_a_overruns},
                               {"only_b_overruns", p.only_b_overruns},
                               {"mcnemar_exact_p", p.mcnemar_p}});
        if (p.strata.empty()) continue;
        Json strata = Json::array();
        for (const StratumDifference& d : p.strata)
            strata.push_back({{"stratum", d.stratum}, {"stop_distance_difference_m", difference(d.stop_distance_difference_m)}});
        comparisons.back()["strata"] = strata;
    }
    j["comparisons"] = comparisons;

    Json criteria = Json::array();
    for (const CriterionResult& r : s.criteria) {
        Json cj{{"name", r.criterion->name},
                {"metric", r.criterion->metric.name},
                {"configuration", id(r.configuration)},
                {"per", r.criterion->per == CriterionPer::flight_hour ? "flight-hour" : "landing"},
                {"value", r.value}};
        if (!r.undefined.empty()) cj["undefined"] = r.undefined;
        if (r.bound) cj["bound"] = *r.bound;
        if (r.cov) {
            cj["cov"] = *r.cov;
            cj["bound_meaning"] = "the estimate with a margin of " + shortest_text(kSubsetCovMargin) +
                                  " estimated CoVs, not a confidence bound";
        }
        if (r.criterion->max) cj["max"] = *r.criterion->max;
        if (r.criterion->min) cj["min"] = *r.criterion->min;
        if (r.criterion->stratum) cj["stratum"] = criterion_stratum_name(*r.criterion->stratum);
        if (!r.criterion->input.empty()) cj["input"] = r.criterion->input;
        if (!r.criterion->output.empty()) cj["output"] = r.criterion->output;
        if (!r.cov) cj["confidence"] = r.criterion->confidence;
        cj["holds"] = r.holds;
        criteria.push_back(cj);
    }
    j["criteria"] = criteria;
    j["all_criteria_hold"] = s.all_criteria_hold;
    return j;
}

}  // namespace isbs
