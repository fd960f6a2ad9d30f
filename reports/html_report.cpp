#include "html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "configurations.h"
#include "html_text.h"
#include "engine.h"
#include "sensitivity_html.h"
#include "subset_report.h"
#include "subset_statistics.h"
#include "svg_plot.h"
#include "tyre.h"
#include "text.h"

namespace isbs {
namespace {

std::string config_id(Configuration c) { return std::string(configuration_info(c).id); }

/// One tick of a re-simulated run, decimated for plotting.
class TraceRecorder : public TickObserver {
public:
    explicit TraceRecorder(const Parameters& plant) : plant_(plant) {}
    void on_tick(const TickSample& s) override {
        if (tick_++ % 10 != 0) return;
        time.push_back(s.time_s);
        ground_speed.push_back(s.state[kGroundSpeed]);
        wheel_speed.push_back(s.state[kWheelSpeed] * plant_.wheel.radius_m);
        slip.push_back(slip_ratio(plant_, s.state[kGroundSpeed], s.state[kWheelSpeed]));
        supply_mpa.push_back(s.state[kSupplyPressure] * 1e-6);
        brake_mpa.push_back(s.state[kBrakePressure] * 1e-6);
    }
    std::vector<double> time, ground_speed, wheel_speed, slip, supply_mpa, brake_mpa;

private:
    const Parameters& plant_;
    long tick_ = 0;
};

void write_style(std::ostream& out) {
    out << "<style>\n"
           "body{font-family:system-ui,sans-serif;margin:2rem auto;max-width:1100px;padding:0 1rem;color:#222;"
           "line-height:1.4}\n"
           "h1{font-size:1.6rem}h2{font-size:1.25rem;border-bottom:1px solid #ccc;padding-bottom:.2rem;margin-top:2rem}"
           "h3{font-size:1.05rem}\n"
           "table{border-collapse:collapse;margin:.5rem 0;font-size:.9rem}th,td{border:1px solid #ddd;"
           "padding:.25rem .5rem;text-align:left;vertical-align:top}th{background:#f4f4f4}\n"
           "td.n{text-align:right;font-variant-numeric:tabular-nums}.dim{color:#666}\n"
           ".pass{color:#fff;background:#1a7f37;padding:0 .4rem;border-radius:3px}"
           ".fail{color:#fff;background:#cf222e;padding:0 .4rem;border-radius:3px}\n"
           ".verdict{font-size:1.2rem;padding:.6rem 1rem;border-radius:6px;margin:1rem 0}"
           ".verdict.ok{background:#dafbe1}.verdict.bad{background:#ffebe9}\n"
           "code{background:#f4f4f4;padding:.1rem .3rem;border-radius:3px;font-size:.85rem}\n"
           ".plots{display:flex;flex-wrap:wrap;gap:1rem}.plots svg{max-width:100%;height:auto}\n"
           "@media print{body{margin:0;max-width:none}.plots{display:block}h2{break-after:avoid}"
           "svg{break-inside:avoid}}\n"
           "</style>\n";
}

void write_verdict(std::ostream& out, const CampaignStatistics& s) {
    long failing = 0;
    for (const auto& r : s.criteria) failing += r.holds ? 0 : 1;
    out << "<h2 id=verdict>Verdict</h2>\n<div class=\"verdict " << (failing ? "bad" : "ok") << "\">"
        << (failing ? "<span class=fail>FAIL</span> " + std::to_string(failing) + " of " +
                          std::to_string(s.criteria.size()) + " criteria fail"
                    : "<span class=pass>PASS</span> all " + std::to_string(s.criteria.size()) + " criteria hold")
        << "</div>\n<table><tr><th>criterion</th><th>configuration</th><th>metric</th><th>value</th>"
           "<th>confidence bound</th><th>limit</th><th>result</th></tr>\n";
    for (const auto& r : s.criteria) {
        std::string limit;
        if (r.criterion->max) limit += "≤ " + html_number(*r.criterion->max);
        if (r.criterion->min) limit += (limit.empty() ? "" : ", ") + std::string("≥ ") + html_number(*r.criterion->min);
        if (r.criterion->per == CriterionPer::flight_hour) limit += " per flight hour";
        out << "<tr><td>" << xml_escape(r.criterion->name) << "</td><td>" << config_id(r.configuration) << "</td><td><code>"
            << r.criterion->metric.name << "</code>" << (r.criterion->stratum ? " (" + std::string(criterion_stratum_name(*r.criterion->stratum)) + ")" : "")
            << "</td><td class=n>" << (r.undefined.empty() ? html_number(r.value) : xml_escape(r.undefined))
            << "</td><td class=n>" << (r.bound ? html_number(*r.bound) : "–")
            << (r.cov ? " <span class=dim>(estimate × (1 ± " + html_number(kSubsetCovMargin) + " CoV), CoV " + html_number(*r.cov) +
                            ": a margin, not a confidence bound)</span>"
                      : "")
            << "</td><td>" << limit << "</td><td>" << (r.holds ? "<span class=pass>PASS</span>" : "<span class=fail>FAIL</span>")
            << "</td></tr>\n";
    }
    out << "</table>\n";
}

/// The mode's settings after its name, e.g. ", bias 1000" (the random design and subset: none).
std::string mode_settings_text(const Campaign& c) {
    if (const auto* stratified = c.settings_if<StratifiedSettings>())
        return ", fault combinations up to order " + std::to_string(stratified->max_order);
    if (const auto* importance = c.settings_if<ImportanceSettings>()) return ", bias " + html_number(importance->bias);
    if (c.replicated_design())
        return ", design " + std::string(design_name(c.settings<MonteCarloSettings>().design)) + " in " +
               std::to_string(c.replicates()) + " independent replicates of " + std::to_string(c.runs / c.replicates()) +
               " runs (probability and mean intervals: Student-t over the replicates)";
    if (const auto* sensitivity = c.settings_if<SensitivitySettings>())
        return ", pick-freeze design of " + std::to_string(sensitivity->base_samples) +
               " base rows (statistics below: blocks A and B, " + std::to_string(2 * sensitivity->base_samples) +
               " independent runs)";
    return "";
}

/// The runs per configuration: equal per stratum, or allocated to a target.
std::string runs_text(const Campaign& c) {
    if (const auto* subset = c.settings_if<SubsetSettings>())
        return "adaptive: " + std::to_string(subset->samples_per_level) + " landings a level (" +
               html_number(subset->level_probability * 100) + " % of them seed the next level's chains), until the runway "
               "length is reached or " + std::to_string(subset->max_levels) + " levels, per configuration";
    if (c.allocation == RunAllocation::equal)
        return std::to_string(c.runs) + (c.in_mode<StratifiedSettings>() ? " per stratum" : "") + " per configuration";
    long total = 0;
    for (const long n : c.stratum_runs) total += n;
    std::string text = std::to_string(total) + " per configuration, allocated to the strata from their weights for a "
                       "failure-risk upper bound of " + html_number(c.target->upper) + " per " +
                       (c.target->per == CriterionPer::flight_hour ? "flight hour" : "landing") +
                       " if no attributable event occurs, in";
    for (const Configuration k : c.target->configurations) text += " " + config_id(k);
    return text + " (" + std::to_string(c.stratum_runs.front()) + " fault-free, the most)";
}

void write_campaign(std::ostream& out, const Campaign& c) {
    out << "<h2 id=campaign>Campaign</h2>\n<table>"
        << "<tr><th>file</th><td><code>" << xml_escape(c.file) << "</code> <span class=dim>(hash " << c.file_hash
        << ")</span></td></tr><tr><th>scenario</th><td>" << xml_escape(c.scenario.name) << "</td></tr><tr><th>seed</th><td>"
        << c.seed << "</td></tr><tr><th>mode</th><td>" << mode_name(c.mode())
        << mode_settings_text(c)
        << "</td></tr><tr><th>runs</th><td>"
        << runs_text(c) << "</td></tr>"
        << "<tr><th>configurations</th><td>";
    for (const auto k : c.configurations) out << config_id(k) << " ";
    out << "</td></tr><tr><th>runway available</th><td>" << html_number(c.runway_length_m) << " m</td></tr>"
        << "<tr><th>landings per flight hour</th><td>1 per " << html_number(c.flight_hours) << " h</td></tr>"
        << "<tr><th>confidence</th><td>" << html_number(c.confidence) << "</td></tr></table>\n";
    out << "<h3>Uncertain inputs (plant only; the controller keeps the scenario's values)</h3>\n<table>"
           "<tr><th>input</th><th>distribution</th></tr>";
    for (const auto& input : c.inputs)
        out << "<tr><td><code>" << input.key << "</code></td><td>" << xml_escape(describe(input.distribution)) << "</td></tr>";
    out << "</table>\n<h3>Faults</h3>\n<table><tr><th>fault</th><th>probability per landing</th><th>onset (s)</th>"
           "<th>parameters</th></tr>";
    for (const auto& f : c.faults) {
        out << "<tr><td>" << f.name << "</td><td class=n>" << html_number(f.probability) << "</td><td>"
            << xml_escape(describe(f.onset_s)) << "</td><td>";
        if (!f.mode.names.empty()) out << "mode " << xml_escape(f.mode.describe()) << "; ";
        for (const auto& p : f.parameters) out << p.key << " " << xml_escape(describe(p.distribution)) << "; ";
        out << "</td></tr>";
    }
    out << "</table>\n";
}

/// An order statistic of stop distance: "≥ value (censored)" when runs that did not stop reach it.
std::string order_statistic(const DistributionSummary& summary, double value) {
    return summary.is_censored(value) ? "≥ " + html_number(value) + " <span class=dim>(censored)</span>" : html_number(value);
}

void write_cut_sets(std::ostream& out, const Campaign& campaign, const CampaignStatistics& s) {
    out << "<h3>Cut sets of the failure condition (fault combinations with attributable overruns)</h3>\n"
           "<p class=dim>Ranked by contribution w·k/n to the failure risk; conditional = P(attributable overrun | "
           "combination) with its " << html_number(campaign.confidence * 100, 3) << " % Clopper-Pearson interval. Also in "
           "<code>cutsets.csv</code> and, as Open-PSA fault trees, <code>fault_trees.xml</code>.</p>\n";
    for (const auto& c : s.configurations) {
        const FailureCutSets& cuts = c.cut_sets;
        out << "<p><strong>" << config_id(c.configuration) << "</strong>: ";
        if (cuts.cut_set_count == 0) {
            out << "no attributable overrun observed; failure risk upper bound " << html_number(cuts.upper)
                << " per landing.</p>\n";
            continue;
        }
        out << cuts.cut_set_count << " cut sets; ";
        if (campaign.plain_sampling())
            out << "their contributions, post-stratified by fault combination, sum to " << html_number(cuts.estimate)
                << " (upper bound " << html_number(cuts.upper) << ") per landing; the failure risk above is the plain k/n";
        else
            out << "failure risk " << html_number(cuts.estimate) << " (upper bound " << html_number(cuts.upper) << ") per landing";
        out << ".</p>\n<table><tr><th>rank</th><th>combination</th>"
               "<th>P(combination)</th><th>runs</th><th>attributable overruns</th><th>conditional</th>"
               "<th>contribution</th><th>cumulative share</th></tr>";
        for (long k = 0; k < cuts.cut_set_count; ++k) {
            const CutSet& cut = cuts.combinations[static_cast<std::size_t>(k)];
            out << "<tr><td class=n>" << k + 1 << "</td><td>" << xml_escape(cut.label)
                << (cut.minimal ? "" : " <span class=dim>(not minimal: a sub-combination already causes it)</span>")
                << "</td><td class=n>" << html_number(cut.weight) << "</td><td class=n>" << cut.trials << "</td><td class=n>"
                << cut.events << "</td><td class=n>" << html_interval(cut.conditional) << "</td><td class=n>"
                << html_number(cut.contribution) << "</td><td class=n>" << html_number(100 * cut.cumulative_share, 3) << " %</td></tr>";
        }
        out << "</table>\n";
    }
}

/// Stratified mode: each fault combination's weight and runs and, per configuration,
/// its attributable overruns, or where its landings come from when a fault of it is
/// inert there (a structural zero when none acts).
/// Stratified campaigns: what B buys over A given each stratum's faults.
void write_stratum_differences(std::ostream& out, const CampaignStatistics& s) {
    if (s.comparisons.front().strata.empty()) return;
    out << "<p class=dim>The mean above is over the landings the campaign stands for (strata weighted); given "
           "each stratum's faults:</p>\n<table><tr><th>A</th><th>B</th><th>stratum</th><th>runs</th>"
           "<th>mean stop-distance difference A − B (m)</th></tr>";
    for (const auto& p : s.comparisons)
        for (const StratumDifference& d : p.strata)
            out << "<tr><td>" << config_id(p.a) << "</td><td>" << config_id(p.b) << "</td><td>" << xml_escape(d.stratum)
                << "</td><td class=n>" << d.stop_distance_difference_m.n << "</td><td class=n>"
                << html_number(d.stop_distance_difference_m.mean) << " <span class=dim>["
                << html_number(d.stop_distance_difference_m.low) << ", " << html_number(d.stop_distance_difference_m.high)
                << "]</span></td></tr>";
    out << "</table>\n";
}

void write_strata(std::ostream& out, const CampaignStatistics& s) {
    if (s.configurations.empty() || s.configurations.front().strata.empty()) return;
    out << "<h3>Strata (fault combinations)</h3>\n<table><tr><th>stratum</th><th>weight</th>";
    for (const auto& c : s.configurations) out << "<th>" << config_id(c.configuration) << ": attributable overruns / runs</th>";
    out << "</tr>";
    for (std::size_t k = 0; k < s.configurations.front().strata.size(); ++k) {
        const StratumSummary& first = s.configurations.front().strata[k];
        out << "<tr><td>" << xml_escape(first.label) << "</td><td class=n>" << html_number(first.weight) << "</td>";
        for (const auto& c : s.configurations) {
            const StratumSummary& st = c.strata[k];
            out << "<td class=n>" << st.attributable_overruns << " / " << st.runs << " "
                << (st.inert()                ? "<span class=dim>inert in this configuration: exactly 0</span>"
                    : !st.landings_of.empty() ? "<span class=dim>(the landings of " + xml_escape(st.landings_of) + ")</span>"
                                              : html_interval(st.attributable_conditional))
                << "</td>";
        }
        out << "</tr>";
    }
    out << "</table>\n<p class=dim>A fault that breaks a component the configuration lacks is inert there: a stratum "
           "holding it has the landings of the stratum without it (not simulated again), and a stratum whose faults "
           "are all inert is the fault-free landing, adding exactly 0 to the failure risk.</p>\n";
}

void write_statistics(std::ostream& out, const Campaign& campaign, const CampaignStatistics& s) {
    out << "<h2 id=statistics>Statistics per configuration</h2>\n<table><tr><th></th>";
    for (const auto& c : s.configurations) out << "<th>" << config_id(c.configuration) << "</th>";
    out << "</tr>\n";
    const auto row = [&](const std::string& label, auto cell) {
        out << "<tr><th>" << label << "</th>";
        for (const auto& c : s.configurations) out << "<td class=n>" << cell(c) << "</td>";
        out << "</tr>\n";
    };
    row("runs", [](const ConfigurationStatistics& c) { return std::to_string(c.runs); });
    row("stopped", [](const ConfigurationStatistics& c) { return std::to_string(c.stopped); });
    row("overrun (ended past the runway)", [](const ConfigurationStatistics& c) { return std::to_string(c.overrun_terminated); });
    row("not stopped at t_max", [](const ConfigurationStatistics& c) { return std::to_string(c.not_stopped); });
    row("numerical failures", [](const ConfigurationStatistics& c) { return std::to_string(c.numerical_failures); });
    row("censored (no stop: ended past the runway, at t_max or failed)",
        [](const ConfigurationStatistics& c) { return std::to_string(c.stop_distance_m.censored); });
    // pick = pick: a structured binding is captured by copy (clang 14 takes no binding in a capture).
    for (const auto& [label, pick] : std::vector<std::pair<std::string, double DistributionSummary::*>>{
             {"mean", &DistributionSummary::mean}, {"sd", &DistributionSummary::sd}})
        row("stop distance " + label + " (m)", [&, pick = pick](const ConfigurationStatistics& c) {
            return html_number(c.stop_distance_m.*pick) + (c.stop_distance_m.moments_censored() ? " <span class=dim>(with censored runs)</span>" : "");
        });
    for (const auto& [label, pick] : std::vector<std::pair<std::string, double DistributionSummary::*>>{
             {"P50", &DistributionSummary::p50}, {"P90", &DistributionSummary::p90}, {"P95", &DistributionSummary::p95},
             {"P99", &DistributionSummary::p99}, {"P99.9", &DistributionSummary::p999}, {"max", &DistributionSummary::max}})
        row("stop distance " + label + " (m)",
            [&, pick = pick](const ConfigurationStatistics& c) { return order_statistic(c.stop_distance_m, c.stop_distance_m.*pick); });
    for (const auto& [label, pick] : std::vector<std::pair<std::string, double DistributionSummary::*>>{
             {"P50", &DistributionSummary::p50}, {"P99", &DistributionSummary::p99}, {"min", &DistributionSummary::min}})
        row("median brake pressure " + label + " (MPa)",
            [&, pick = pick](const ConfigurationStatistics& c) { return html_number(c.brake_pressure_median_pa.*pick * 1e-6); });
    row("P(overrun) per landing", [](const ConfigurationStatistics& c) { return html_interval(c.overrun); });
    row("performance risk P(overrun, no fault)", [](const ConfigurationStatistics& c) { return html_interval(c.performance_overrun); });
    row("failure risk P(attributable overrun)", [](const ConfigurationStatistics& c) { return html_interval(c.failure_overrun); });
    row("P(overrun, ≥ 1 fault) <span class=dim>(what a crew sees; not the failure condition)</span>",
        [](const ConfigurationStatistics& c) { return html_interval(c.overrun_with_faults); });
    row("twins simulated <span class=dim>(their share of integrator steps)</span>", [](const ConfigurationStatistics& c) {
        const double share = c.twins.run_steps > 0 ? static_cast<double>(c.twins.simulated_steps) /
                                                         static_cast<double>(c.twins.run_steps)
                                                   : 0.0;
        return std::to_string(c.twins.simulated) + " <span class=dim>(" + html_number(100 * share, 3) + " %)</span>";
    });
    out << "</table>\n<p>An overrun is <em>attributable</em> to the faults when the same landing (same inputs, same "
           "configuration) without any fault, its twin, stops on the runway; the failure risk and the hazard classes "
           "count only attributable outcomes.</p>\n<p class=dim>Intervals: " << html_number(campaign.confidence * 100, 3) << " %, "
        << (s.configurations.empty() ? "" : s.configurations.front().overrun.method)
        << (campaign.in_mode<StratifiedSettings>() ? "; residual mass of combinations not enumerated " +
                                                            html_number(s.residual_mass) + " (added to every upper bound)"
                                                      : "")
        << ". Runs that did not stop count as overruns; a stop-distance statistic marked ≥ is a lower bound, because "
           "runs that did not stop (censored at the distance where they ended) reach it.</p>\n";

    out << "<h3>Hazard classification (failure conditions, per flight hour)</h3>\n<table><tr><th>configuration</th>"
           "<th>class</th><th>outcome</th><th>per flight hour</th><th>upper bound</th><th>band</th><th>result</th></tr>";
    for (const auto& c : s.configurations)
        for (const auto& h : c.hazards)
            out << "<tr><td>" << config_id(c.configuration) << "</td><td>" << h.name << "</td><td>" << h.outcome
                << "</td><td class=n>" << html_number(h.per_flight_hour) << "</td><td class=n>" << html_number(h.upper_per_flight_hour)
                << "</td><td class=n>≤ " << html_number(h.band_per_flight_hour) << "</td><td>"
                << (h.holds ? "<span class=pass>PASS</span>" : "<span class=fail>FAIL</span>") << "</td></tr>";
    out << "</table>\n<h3>Single-failure check (stop distance with one failure ≤ 2× fault-free)</h3>\n<table><tr>"
           "<th>configuration</th><th>fault</th><th>runs</th><th>worst stop (m)</th><th>reference (m)</th>"
           "<th>ratio</th><th>result</th></tr>";
    for (const auto& c : s.configurations)
        for (const auto& f : c.single_failures)
            out << "<tr><td>" << config_id(c.configuration) << "</td><td>" << f.fault << "</td><td class=n>" << f.runs
                << "</td><td class=n>" << (f.worst_censored ? "≥ " : "") << html_number(f.worst_stop_distance_m)
                << (f.worst_censored ? " <span class=dim>(did not stop)</span>" : "") << "</td><td class=n>"
                << html_number(f.reference_m) << "</td><td class=n>" << (f.worst_censored ? "≥ " : "") << html_number(f.worst_ratio, 3)
                << "</td><td>"
                << (f.runs == 0 ? "no runs" : f.holds ? "<span class=pass>PASS</span>" : "<span class=fail>FAIL</span>")
                << "</td></tr>";
    out << "</table>\n<h3>Per-fault breakdown</h3>\n<table><tr><th>configuration</th><th>fault</th><th>runs with it</th>"
           "<th>overruns</th><th>P(overrun | present)</th><th>attributable overruns</th>"
           "<th>P(attributable overrun | present)</th></tr>";
    for (const auto& c : s.configurations)
        for (const auto& f : c.faults)
            out << "<tr><td>" << config_id(c.configuration) << "</td><td>" << f.fault
                << (f.acts ? "" : " <span class=dim>(inert in this configuration)</span>") << "</td><td class=n>"
                << f.runs_with << "</td><td class=n>" << f.overruns << "</td><td class=n>" << html_interval(f.conditional)
                << "</td><td class=n>" << f.attributable_overruns << "</td><td class=n>"
                << html_interval(f.attributable_conditional) << "</td></tr>";
    out << "</table>\n";
    write_strata(out, s);
    write_cut_sets(out, campaign, s);
    if (!s.comparisons.empty()) {
        out << "<h3>Paired comparison of configurations (common random numbers)</h3>\n<table><tr><th>A</th><th>B</th>"
               "<th>mean stop-distance difference A − B (m)</th><th>only A overruns</th><th>only B overruns</th>"
               "<th>McNemar exact p</th></tr>";
        for (const auto& p : s.comparisons)
            out << "<tr><td>" << config_id(p.a) << "</td><td>" << config_id(p.b) << "</td><td class=n>"
                << html_number(p.stop_distance_difference_m.mean) << " <span class=dim>[" << html_number(p.stop_distance_difference_m.low)
                << ", " << html_number(p.stop_distance_difference_m.high) << "]</span></td><td class=n>" << p.only_a_overruns
                << "</td><td class=n>" << p.only_b_overruns << "</td><td class=n>" << html_number(p.mcnemar_p) << "</td></tr>";
        out << "</table>\n";
        write_stratum_differences(out, s);
    }
}

void write_plots(std::ostream& out, const Campaign& campaign, const CampaignStatistics& s,
                 const std::vector<Rows>& rows) {
    out << "<h2 id=plots>Plots</h2>\n<div class=plots>\n";
    for (std::size_t c = 0; c < s.configurations.size(); ++c) {
        std::vector<double> distances, pressures;
        long censored = 0;
        for (const Row& row : rows[c]) {
            if (row.censored) ++censored;
            else distances.push_back(row.stop_distance_m);
            if (!std::isnan(row.brake_pressure_median_pa)) pressures.push_back(row.brake_pressure_median_pa * 1e-6);
        }
        const std::string id = config_id(s.configurations[c].configuration);
        const std::string not_shown = censored ? "; " + std::to_string(censored) + " did not stop, not shown" : "";
        out << histogram({"Stop distance, " + id + " (runs that stopped" + not_shown + ")",
                          {"stop distance from touchdown (m)"}, {"runs"}},
                         distances, 40, campaign.runway_length_m, "runway end")
            << '\n'
            << histogram({"Median brake pressure while anti-skid is on, " + id, {"brake pressure (MPa)"}, {"runs"}},
                         pressures, 30)
            << '\n';
    }
    std::vector<Series> curves;
    std::vector<Band> bands;
    for (const auto& c : s.configurations) {
        Series curve{config_id(c.configuration), {}, {}};
        Band band{{}, {}, {}, config_id(c.configuration) + " " + html_number(campaign.confidence * 100, 3) + " % band"};
        for (const auto& p : c.exceedance) {
            curve.x.push_back(p.distance_m);
            curve.y.push_back(p.exceedance.probability);
            band.x.push_back(p.distance_m);
            band.low.push_back(p.exceedance.ci_low);
            band.high.push_back(p.exceedance.ci_high);
        }
        curves.push_back(curve);
        bands.push_back(band);
    }
    out << line_plot({"Exceedance of stop distance P(D > d) (runs that did not stop exceed every d)", {"stop distance d (m)"}, {"probability per landing", true}},
                     curves, bands, true)
        << '\n';
    std::vector<std::string> categories;
    std::vector<Series> groups;
    for (const auto& c : s.configurations) categories.push_back(config_id(c.configuration));
    Series upper{"P(overrun) upper bound", {}, {}}, failure{"failure risk (attributable) upper bound", {}, {}};
    for (const auto& c : s.configurations) {
        upper.y.push_back(c.overrun.ci_high);
        failure.y.push_back(c.failure_overrun.ci_high);
    }
    out << bar_chart({"Configuration comparison: overrun probability (upper bounds)", {"configuration"},
                      {"probability per landing", true}},
                     categories, {upper, failure})
        << '\n';
    if (!campaign.faults.empty()) {
        std::vector<std::string> faults;
        for (const auto& f : campaign.faults) faults.push_back(f.name);
        std::vector<Series> per_fault;
        for (const auto& c : s.configurations) {
            Series series{config_id(c.configuration), {}, {}};
            for (const auto& f : c.faults) series.y.push_back(f.conditional.probability);
            per_fault.push_back(series);
        }
        out << bar_chart({"Per-fault breakdown: P(overrun | fault present)", {"fault"}, {"probability"}}, faults, per_fault)
            << '\n';
    }
    out << "</div>\n";
}

void write_worst_runs(std::ostream& out, const Campaign& campaign, const std::vector<Rows>& rows, int count) {
    struct Worst {
        std::size_t configuration;
        const Row* row;
    };
    std::vector<Worst> all;
    for (std::size_t c = 0; c < rows.size(); ++c)
        for (const Row& row : rows[c]) all.push_back({c, &row});
    std::stable_sort(all.begin(), all.end(),
                     [](const Worst& a, const Worst& b) { return a.row->stop_distance_m > b.row->stop_distance_m; });
    if (all.size() > static_cast<std::size_t>(count)) all.resize(static_cast<std::size_t>(count));
    const std::vector<Stratum> strata = campaign_strata(campaign);
    out << "<h2 id=worst>Worst runs</h2>\n";
    for (const Worst& w : all) {
        const Configuration configuration = campaign.configurations[w.configuration];
        const std::string stratum = strata[static_cast<std::size_t>(w.row->stratum)].label;
        std::string command = "isbs replay " + campaign.file + " --run " + std::to_string(w.row->run) + " --config " +
                              config_id(configuration);
        if (campaign.in_mode<StratifiedSettings>()) command += " --stratum " + stratum;
        const Parameters plant = run_plant(campaign, w.row->stratum, w.row->run);  // its own sampled plant
        TraceRecorder trace(plant);
        const RunRecord record =
            replay_run(campaign, w.row->stratum, w.row->run, static_cast<int>(w.configuration), &trace);
        std::string faults;
        for (std::size_t f = 0; f < record.faults.size(); ++f)
            if (record.faults[f].present)
                faults += (faults.empty() ? "" : ", ") + campaign.faults[f].name + " @ " +
                          html_number(record.faults[f].onset_s) + " s";
        out << "<h3>Run " << w.row->run << ", " << config_id(configuration)
            << (campaign.in_mode<StratifiedSettings>() ? ", stratum " + stratum : "") << ": "
            << (w.row->censored ? "≥ " : "") << html_number(w.row->stop_distance_m) << " m, " << status_name(w.row->status)
            << "</h3>\n<p>Fault-free twin: "
            << (std::isnan(w.row->twin_stop_distance_m) ? std::string("not needed")
                                                        : html_number(w.row->twin_stop_distance_m) + " m")
            << (w.row->attribution == Attribution::none ? "" : "; attributable " + std::string(attribution_name(w.row->attribution)))
            << ". Faults: "
            << (faults.empty() ? "none" : xml_escape(faults)) << ". Replay: <code>" << xml_escape(command)
            << "</code></p>\n<div class=plots>\n"
            << line_plot({"Speeds", {"time (s)"}, {"speed (m/s)"}},
                         {{"ground speed v", trace.time, trace.ground_speed}, {"wheel speed ωR", trace.time, trace.wheel_speed}})
            << line_plot({"Slip", {"time (s)"}, {"slip ratio", false, -0.05, 1.0}}, {{"slip", trace.time, trace.slip}})
            << line_plot({"Pressures", {"time (s)"}, {"pressure (MPa)"}},
                         {{"supply p_s", trace.time, trace.supply_mpa}, {"brake p_b", trace.time, trace.brake_mpa}})
            << "</div>\n";
    }
}

void write_provenance(std::ostream& out, const Provenance& p) {
    out << "<h2 id=provenance>Provenance</h2>\n<table><tr><th>isbs</th><td>" << xml_escape(p.version) << " ("
        << xml_escape(p.git_commit) << ")</td></tr><tr><th>compiler</th><td>" << xml_escape(p.compiler)
        << "</td></tr><tr><th>host</th><td>" << xml_escape(p.host) << "</td></tr><tr><th>started</th><td>"
        << xml_escape(p.started_utc) << "</td></tr><tr><th>threads</th><td>" << p.threads
        << "</td></tr><tr><th>wall time</th><td>" << html_number(p.wall_time_s) << " s"
        << (p.shards > 0 ? " (the merge of " + std::to_string(p.shards) + " shards; the shards took " +
                               (p.shards_wall_time_s ? html_number(*p.shards_wall_time_s) + " s together)" : "an unrecorded time)")
                         : "")
        << "</td></tr>"
        << (p.stopped_early ? "<tr><th>stopping rule</th><td>ended the campaign early</td></tr>" : "") << "</table>\n";
}

/// The page up to its first heading (the sections' list follows).
void write_head(std::ostream& out, const Campaign& campaign) {
    out << "<!DOCTYPE html>\n<html lang=en>\n<head>\n<meta charset=utf-8>\n"
           "<meta name=viewport content=\"width=device-width, initial-scale=1\">\n<title>isbs campaign "
        << xml_escape(campaign.name) << "</title>\n";
    write_style(out);
    out << "</head>\n<body>\n<h1>isbs campaign report: " << xml_escape(campaign.name) << "</h1>\n";
}

}  // namespace

void write_html_report(std::ostream& out, const Campaign& campaign, const std::vector<Rows>& rows,
                       const CampaignStatistics& statistics, const Provenance& provenance, int worst_runs) {
    write_head(out, campaign);
    out << "<p class=dim>Sections: <a href=\"#verdict\">verdict</a> · <a href=\"#campaign\">campaign</a> · "
           "<a href=\"#statistics\">statistics</a> · "
        << (campaign.in_mode<SensitivitySettings>() ? "<a href=\"#sensitivity\">sensitivity</a> · " : "")
        << "<a href=\"#plots\">plots</a> · <a href=\"#worst\">worst runs</a> · "
           "<a href=\"#provenance\">provenance</a></p>\n";
    write_verdict(out, statistics);
    write_campaign(out, campaign);
    write_statistics(out, campaign, statistics);
    if (campaign.in_mode<SensitivitySettings>()) write_sensitivity_section(out, campaign, statistics);
    write_plots(out, campaign, statistics, rows);
    write_worst_runs(out, campaign, rows, worst_runs);
    write_provenance(out, provenance);
    out << "</body>\n</html>\n";
}

void write_subset_html_report(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics,
                              const Provenance& provenance) {
    write_head(out, campaign);
    out << "<p class=dim>Sections: <a href=\"#verdict\">verdict</a> · <a href=\"#campaign\">campaign</a> · "
           "<a href=\"#subset\">subset simulation</a> · <a href=\"#provenance\">provenance</a></p>\n";
    write_verdict(out, statistics);
    write_campaign(out, campaign);
    write_subset_section(out, campaign, statistics);
    write_provenance(out, provenance);
    out << "</body>\n</html>\n";
}

}  // namespace isbs
