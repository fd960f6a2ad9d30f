// The campaign engine: results independent of the thread count, resumable without
// a changed byte, replayable run by run, common random numbers across
// configurations, independent streams, and estimators that agree.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "allocation.h"
#include "campaign_rows.h"
#include "campaign_test_support.h"
#include "checkpoint.h"
#include "sampler.h"

using namespace isbs;
using isbs::test::run_in_process;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(csv);
    std::string line;
    while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream fields(line);
        while (std::getline(fields, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        rows.push_back(cells);
    }
    return rows;
}

std::string without_provenance(const std::string& summary_path) {
    std::string text = isbs::test::read_text(summary_path);
    const auto start = text.find("\"provenance\"");
    const auto end = text.find('}', start);
    return text.erase(start, end - start);
}

}  // namespace

TEST_CASE("campaign outputs are byte-identical on 1, 2 and 4 threads", "[campaigns][determinism]") {
    std::string csv[3], summary[3], cut_sets[3], fault_trees[3];
    int i = 0;
    for (const int threads : {1, 2, 4}) {
        const std::string dir = isbs::test::make_temp_dir();
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out out --threads " +
                                      std::to_string(threads),
                                  dir);
        REQUIRE(run.exit_code == 0);
        csv[i] = isbs::test::read_text(dir + "/out/runs.csv");
        summary[i] = without_provenance(dir + "/out/summary.json");
        cut_sets[i] = isbs::test::read_text(dir + "/out/cutsets.csv");
        fault_trees[i] = isbs::test::read_text(dir + "/out/fault_trees.xml");
        CHECK_FALSE(std::filesystem::exists(dir + "/out/checkpoint.bin"));
        ++i;
    }
    REQUIRE(csv[0].size() > 1000);
    CHECK(csv[1] == csv[0]);
    CHECK(csv[2] == csv[0]);
    CHECK(summary[1] == summary[0]);
    CHECK(summary[2] == summary[0]);
    REQUIRE(cut_sets[0].find("pump-shaft-shear") != std::string::npos);
    for (int k = 1; k < 3; ++k) {
        CHECK(cut_sets[k] == cut_sets[0]);
        CHECK(fault_trees[k] == fault_trees[0]);
    }
}

TEST_CASE("an interrupted campaign resumes to the same bytes as an uninterrupted one", "[campaigns][resume]") {
    const Campaign campaign = load_campaign(test_campaign("determinism.toml"));
    const auto whole = run_in_process(campaign, 2);

    const std::string checkpoint = isbs::test::make_temp_dir() + "/checkpoint.bin";
    std::atomic<bool> interrupt{false};
    const auto first = run_in_process(campaign, 2, checkpoint, false, &interrupt, [&](const EngineProgress& p) {
        if (p.items_done >= 20) interrupt.store(true);
    });
    REQUIRE(first.result.interrupted);
    const auto resumed = run_in_process(campaign, 2, checkpoint, true);
    REQUIRE_FALSE(resumed.result.interrupted);
    CHECK(resumed.runs_csv == whole.runs_csv);
}

TEST_CASE("cli: Ctrl-C keeps finished runs, exits 130, and --resume completes the same outputs",
          "[campaigns][resume][cli]") {
    const std::string dir = isbs::test::make_temp_dir();
    const auto reference = run_isbs("run " + test_campaign("determinism.toml") + " --out whole --threads 2", dir);
    REQUIRE(reference.exit_code == 0);
    // Interrupt as soon as the first run of the campaign has been written (give up after 30 s).
    const std::string checkpoint = dir + "/cut/checkpoint.bin";
    const std::string command = "run " + test_campaign("determinism.toml") + " --out " + dir + "/cut --threads 1 2>" + dir + "/cut.err & " +
                                "pid=$!; for i in $(seq 3000); do [ -s " + checkpoint + " ] && [ $(stat -c %s " +
                                checkpoint + ") -gt 64 ] && break; sleep 0.01; done; kill -INT $pid; wait $pid";
    const auto interrupted = run_isbs(command, dir);
    CHECK(interrupted.exit_code == 130);
    CHECK_THAT(isbs::test::read_text(dir + "/cut.err"), Catch::Contains("--resume"));
    CHECK(std::filesystem::exists(dir + "/cut/checkpoint.bin"));
    CHECK_FALSE(std::filesystem::exists(dir + "/cut/runs.csv"));
    const auto resumed = run_isbs("run " + test_campaign("determinism.toml") + " --out cut --threads 2 --resume", dir);
    REQUIRE(resumed.exit_code == 0);
    CHECK(isbs::test::read_text(dir + "/cut/runs.csv") == isbs::test::read_text(dir + "/whole/runs.csv"));
}

TEST_CASE("replay of a run equals its row of runs.csv to the last digit", "[campaigns][replay]") {
    const std::string dir = isbs::test::make_temp_dir();
    REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --out out", dir).exit_code == 0);
    const auto rows = csv_rows(isbs::test::read_text(dir + "/out/runs.csv"));
    const auto& header = rows.front();
    int replayed = 0;
    for (std::size_t r = 1; r < rows.size() && replayed < 6; r += 7) {
        const auto& row = rows[r];
        const auto run = run_isbs("replay " + test_campaign("determinism.toml") + " --run " + row[0] + " --config " +
                                      row[2] + " --json",
                                  dir);
        REQUIRE(run.exit_code == 0);
        for (std::size_t c = 0; c < header.size(); ++c) {
            INFO("run " << row[0] << " " << row[2] << " column " << header[c]);
            CHECK_THAT(run.out, Catch::Contains("\"" + header[c] + "\": \"" + row[c] + "\""));
        }
        ++replayed;
    }
    CHECK(replayed == 6);
}

TEST_CASE("common random numbers: run k has the same inputs and faults in every configuration",
          "[campaigns][crn]") {
    const Campaign campaign = load_campaign(test_campaign("determinism.toml"));
    const auto rows = csv_rows(run_in_process(campaign, 2).runs_csv);
    const auto& header = rows.front();
    const auto first_result = static_cast<std::size_t>(std::find(header.begin(), header.end(), "status") - header.begin());
    std::size_t compared = 0;
    for (std::size_t r = 1; r + 1 < rows.size(); r += 2) {
        REQUIRE(rows[r][0] == rows[r + 1][0]);
        CHECK(rows[r][2] != rows[r + 1][2]);
        for (std::size_t c = 3; c < first_result; ++c) CHECK(rows[r][c] == rows[r + 1][c]);
        ++compared;
    }
    CHECK(compared == static_cast<std::size_t>(campaign.runs));
}

TEST_CASE("each input has its own stream: adding a fault leaves the other draws of run k unchanged",
          "[campaigns][streams]") {
    Campaign base = load_campaign(test_campaign("determinism.toml"));
    Campaign more = base;
    CampaignFault extra = more.faults.front();
    extra.kind = FaultKind::relief_stuck_open;
    extra.name = "relief-stuck-open";
    extra.parameters = {{"k_stuck", more.faults.front().onset_s}};
    more.faults.insert(more.faults.begin(), extra);
    const RunSampler a(base), b(more);
    const Stratum all = campaign_strata(base).front();
    SampledRun ra, rb;
    for (long k = 0; k < 50; ++k) {
        a.sample(all, k, ra);
        b.sample(all, k, rb);
        CHECK(ra.inputs == rb.inputs);
        for (std::size_t f = 0; f < base.faults.size(); ++f) {
            CHECK(ra.faults[f].present == rb.faults[f + 1].present);
            CHECK(ra.faults[f].onset_s == rb.faults[f + 1].onset_s);
            CHECK(ra.faults[f].severity == rb.faults[f + 1].severity);
        }
    }
}

TEST_CASE("stratified and importance estimates agree with plain Monte Carlo within their intervals",
          "[campaigns][estimators]") {
    Campaign mc = load_campaign(test_campaign("estimators.toml"));
    Campaign stratified = mc;
    stratified.mode_settings = StratifiedSettings{.max_order = 3};
    stratified.runs = 45;  // 8 strata × 45 = 360 landings, as many as plain Monte Carlo
    apply_allocation(stratified);
    Campaign importance = mc;
    importance.mode_settings = ImportanceSettings{.bias = 1.5};
    apply_allocation(importance);

    const auto plain = run_in_process(mc, 2).statistics.configurations.front();
    const auto strat = run_in_process(stratified, 2).statistics.configurations.front();
    const auto weighted = run_in_process(importance, 2).statistics.configurations.front();
    INFO("plain " << plain.overrun.probability << " [" << plain.overrun.ci_low << ", " << plain.overrun.ci_high << "]");
    INFO("stratified " << strat.overrun.probability << " [" << strat.overrun.ci_low << ", " << strat.overrun.ci_high << "]");
    INFO("importance " << weighted.overrun.probability << " [" << weighted.overrun.ci_low << ", "
                       << weighted.overrun.ci_high << "], weighted " << weighted.overrun.weighted_estimate.value_or(-1));
    REQUIRE(plain.overrun.events > 20);
    CHECK(strat.overrun.probability >= plain.overrun.ci_low);
    CHECK(strat.overrun.probability <= plain.overrun.ci_high);
    CHECK(plain.overrun.probability >= strat.overrun.ci_low);
    CHECK(plain.overrun.probability <= strat.overrun.ci_high);
    CHECK(weighted.overrun.probability >= plain.overrun.ci_low);
    CHECK(weighted.overrun.probability <= plain.overrun.ci_high);
    CHECK(*weighted.overrun.weighted_estimate >= plain.overrun.ci_low);
    CHECK(*weighted.overrun.weighted_estimate <= plain.overrun.ci_high);
    CHECK(*weighted.overrun.effective_sample_size > 50);
    // With every combination enumerated nothing is left over.
    CHECK(residual_mass(stratified) < 1e-15);
}

TEST_CASE("stratified strata carry exact weights and the residual mass is what they leave out",
          "[campaigns][strata]") {
    Campaign c = load_campaign(test_campaign("estimators.toml"));
    c.mode_settings = StratifiedSettings{.max_order = 1};
    const auto strata = campaign_strata(c);
    REQUIRE(strata.size() == 4);
    CHECK(strata[0].label == "no-fault");
    CHECK(strata[0].weight == Approx(0.8 * 0.7 * 0.9));
    CHECK(strata[1].label == "pump-shaft-shear");
    CHECK(strata[1].weight == Approx(0.2 * 0.7 * 0.9));
    double total = 0;
    for (const auto& s : strata) total += s.weight;
    CHECK(residual_mass(c) == Approx(1 - total));
    CHECK(residual_mass(c) == Approx(0.2 * 0.3 * 0.9 + 0.2 * 0.7 * 0.1 + 0.8 * 0.3 * 0.1 + 0.2 * 0.3 * 0.1));
}

TEST_CASE("cli: run exits 1 when a criterion fails and names it", "[campaigns][cli]") {
    const std::string dir = isbs::test::make_temp_dir();
    const auto run = run_isbs("run " + test_campaign("estimators.toml") + " --out out", dir);
    CHECK(run.exit_code == 0);  // no criteria: nothing fails
    const std::string strict = dir + "/strict.toml";
    std::ofstream(strict) << isbs::test::read_text(test_campaign("determinism.toml"))
                          << "\n[[criteria]]\nname = \"impossible\"\nmetric = \"stop_distance_max_m\"\nmax = 10\n";
    const auto failing = run_isbs("run " + strict + " --out strict", dir);
    CHECK(failing.exit_code == 1);
    CHECK_THAT(failing.out, Catch::Contains("FAIL impossible"));
    CHECK_THAT(isbs::test::read_text(dir + "/strict/summary.json"), Catch::Contains("\"holds\": false"));
}

TEST_CASE("cli: a target half-width stops the campaign at the first block that reaches it", "[campaigns][stopping]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::string text = isbs::test::read_text(test_campaign("determinism.toml"));
    text.replace(text.find("runs = 48"), 9, "runs = 640\ntarget_half_width = 0.2");
    std::ofstream(dir + "/stopping.toml") << text;
    const auto run = run_isbs("run stopping.toml --out out", dir);
    REQUIRE(run.exit_code == 0);
    const std::string summary = isbs::test::read_text(dir + "/out/summary.json");
    CHECK_THAT(summary, Catch::Contains("\"runs\": 640") && Catch::Contains("\"runs_done\": 64,"));
    CHECK_THAT(summary, Catch::Contains("\"stopped_early\": true"));
    // Two configurations × 64 runs, and the header.
    const std::string csv = isbs::test::read_text(dir + "/out/runs.csv");
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 129);
}

TEST_CASE("a criterion over no runs, or over a statistic the runs cannot define, fails and says why",
          "[campaigns][criteria]") {
    const std::string dir = isbs::test::make_temp_dir();
    // Every landing has the fault (p = 0.999, 3 runs): the no-fault selection is empty at run time.
    std::ofstream(dir + "/empty.toml") << R"(
[campaign]
name = "empty"
runs = 3
seed = 2
runway_length_m = 2500
[set]
"run.t_max" = 150
[[faults]]
id = "servo-leakage"
probability = 0.999
[[criteria]]
name = "fault-free stops"
metric = "stop_distance_p99_m"
stratum = "no-fault"
max = 2000
[[criteria]]
name = "spread of one run"
metric = "stop_distance_sd_m"
max = 100
)";
    const auto run = run_isbs("run empty.toml --out out", dir);
    CHECK(run.exit_code == 1);
    CHECK_THAT(run.out, Catch::Contains("FAIL fault-free stops [isbs]: stop_distance_p99_m = no runs in stratum no-fault"));
    CHECK_THAT(isbs::test::read_text(dir + "/out/junit.xml"), Catch::Contains("no runs in stratum no-fault"));
    std::ofstream(dir + "/one.toml") << R"(
[campaign]
name = "one"
runs = 1
seed = 2
runway_length_m = 2500
[set]
"run.t_max" = 150
[[criteria]]
name = "spread of one run"
metric = "stop_distance_sd_m"
max = 100
)";
    const auto one = run_isbs("run one.toml --out out1", dir);
    CHECK(one.exit_code == 1);
    CHECK_THAT(one.out, Catch::Contains("stop_distance_sd_m = undefined over 1 run(s)"));
}

TEST_CASE("a replayed run's trace is evaluated on the run's own sampled plant", "[campaigns][replay]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/radius.toml") << R"(
[campaign]
name = "radius"
runs = 4
seed = 9
runway_length_m = 2500
[set]
"run.t_max" = 150
[inputs]
"wheel.radius" = { uniform = { min = 0.45, max = 0.50 } }
)";
    const auto replay = run_isbs("replay radius.toml --run 2 --trace t.csv --trace-every 50 --json", dir);
    REQUIRE(replay.exit_code == 0);
    const auto radius_at = replay.out.find("\"wheel.radius\": \"");
    REQUIRE(radius_at != std::string::npos);
    const double radius_m = std::stod(replay.out.substr(radius_at + 17));
    REQUIRE(std::abs(radius_m - 0.56) > 0.05);  // far from the scenario's own 0.56 m
    const auto rows = csv_rows(isbs::test::read_text(dir + "/t.csv"));
    REQUIRE(rows.size() > 10);
    const auto column = [&](const std::string& name) {
        return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
    };
    const std::size_t v = column("v_mps"), omega = column("omega_radps"), slip = column("slip");
    REQUIRE(slip < rows[0].size());
    for (std::size_t i = 5; i < rows.size(); ++i) {  // while rolling fast: s = (v − ωR) / v
        const double speed = std::stod(rows[i][v]);
        if (speed < 20) break;
        CHECK(std::stod(rows[i][slip]) == Approx((speed - std::stod(rows[i][omega]) * radius_m) / speed).margin(1e-9));
    }
}

TEST_CASE("records read range by range equal one pass, twins included, and tallies merged block by block equal one "
          "tally", "[campaign][stopping]") {
    // Runs allocated to a target: the strata hold different runs, so a stratum's runs in a
    // range need no-fault twins from before it.
    const Campaign campaign = load_campaign(test_campaign("target-allocation.toml"));
    const std::string path = isbs::test::make_temp_dir() + "/checkpoint.bin";
    Checkpoint checkpoint(path, RecordCodec(campaign), false);
    EngineOptions options;
    options.threads = 2;
    REQUIRE(run_campaign(campaign, checkpoint, options).runs_done == campaign.runs);

    const auto key = [](const Row& r) {
        return std::tuple(r.stratum, r.run, r.stop_distance_m, r.twin_stop_distance_m, static_cast<int>(r.attribution));
    };
    const std::vector<Rows> whole = read_rows(campaign, checkpoint, campaign.runs);
    const std::vector<Stratum> strata = campaign_strata(campaign);
    const long cuts[] = {0, campaign.runs / 5, campaign.runs / 2, campaign.runs - 1, campaign.runs};
    for (std::size_t c = 0; c < campaign.configurations.size(); ++c) {
        INFO("configuration " << c);
        EventTally merged(campaign, strata, [](const Row& r) { return r.overrun; }, every_combination());
        std::vector<decltype(key(whole[c][0]))> from_ranges, from_whole;
        for (std::size_t i = 0; i + 1 < std::size(cuts); ++i) {
            const Rows block = read_rows(campaign, checkpoint, cuts[i], cuts[i + 1])[c];
            merged.add(block);
            for (const Row& r : block) from_ranges.push_back(key(r));
        }
        for (const Row& r : whole[c]) from_whole.push_back(key(r));
        std::sort(from_ranges.begin(), from_ranges.end());
        std::sort(from_whole.begin(), from_whole.end());
        CHECK(from_ranges == from_whole);  // NaN-free keys: every run has a twin distance in stratified mode

        EventTally once(campaign, strata, [](const Row& r) { return r.overrun; }, every_combination());
        once.add(whole[c]);
        const ProbabilityEstimate a = merged.estimate(campaign.confidence), b = once.estimate(campaign.confidence);
        CHECK(a.events == b.events);
        CHECK(a.trials == b.trials);
        CHECK(a.ci_low == b.ci_low);
        CHECK(a.ci_high == b.ci_high);
        CHECK(a.probability == b.probability);
        CHECK(b.events > 0);  // the comparison is not between two empty tallies
    }
}
