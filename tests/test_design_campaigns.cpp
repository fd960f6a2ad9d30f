// Campaign designs (campaigns/sample_design.h): the random design draws each uniform
// from its own stream as before; lhs and sobol replicates stratify every uncertain
// draw; the pick-freeze runs of a sensitivity campaign hold A's row with one draw from
// B's; probabilities under a replicated design are t-intervals over the replicates;
// and sensitivity and lhs campaigns run end to end, the same at any thread count.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "campaign_file.h"
#include "campaign_rows.h"
#include "campaign_test_support.h"
#include "cli_runner.h"
#include "intervals.h"
#include "random_stream.h"
#include "sample_design.h"
#include "sampler.h"
#include "strata.h"

using namespace isbs;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace {

const char* const kInputsAndFault = R"(
[inputs]
"run.v0" = { uniform = { min = 72, max = 82 } }
"aircraft.mass" = { normal = { mean = 5600, sd = 280 }, min = 4800, max = 6400 }
"servo.tau" = 0.004
runway = { categorical = { dry = 0.7, wet = 0.2, snow = 0.1 } }

[[faults]]
id = "servo-leakage"
probability = 0.3
k = { loguniform = { min = 1, max = 10 } }
)";

Campaign campaign_with(const std::string& campaign_keys) {
    return parse_campaign("[campaign]\nname = \"t\"\nseed = 99\nrunway_length_m = 2500\n" + campaign_keys + kInputsAndFault,
                          "design-test.toml");
}

/// u_i(run) of every draw, through the sampler.
std::vector<double> uniforms_of(const RunSampler& sampler, const Stratum& stratum, long run) {
    SampledRun sampled;
    sampler.sample(stratum, run, sampled);
    return sampled.uniforms;
}

std::string without_provenance(const std::string& path) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(isbs::test::read_text(path));
    j.erase("provenance");
    return j.dump();
}

/// The outputs of `isbs run` on a test campaign at 1 and at 2 threads.
struct TwoRuns {
    std::string summary[2];  ///< summary.json without provenance
    std::string runs_csv[2];
    std::string report[2];
};

TwoRuns run_on_one_and_two_threads(const std::string& campaign) {
    TwoRuns runs;
    for (const int threads : {1, 2}) {
        const std::string dir = isbs::test::make_temp_dir();
        const auto run = run_isbs("run " + test_campaign(campaign) + " --out out --threads " + std::to_string(threads), dir);
        REQUIRE(run.exit_code == 0);
        const auto k = static_cast<std::size_t>(threads - 1);
        runs.summary[k] = without_provenance(dir + "/out/summary.json");
        runs.runs_csv[k] = isbs::test::read_text(dir + "/out/runs.csv");
        runs.report[k] = isbs::test::read_text(dir + "/out/report.html");
    }
    return runs;
}

}  // namespace

TEST_CASE("the random design draws each uniform from its own stream, the draws named as the sampler's streams",
          "[designs]") {
    const Campaign c = campaign_with("runs = 10\n");
    const std::vector<RunDraw> draws = run_draws(c);
    std::vector<std::string> labels;
    for (const RunDraw& d : draws) labels.push_back(d.label);
    // [inputs] in key order (TOML tables are), then each fault's draws.
    CHECK(labels == std::vector<std::string>{"aircraft.mass", "run.v0", "runway", "servo.tau", "servo-leakage.present",
                                             "servo-leakage.onset_s", "servo-leakage.k"});
    CHECK(uncertain_draw_labels(c) ==
          std::vector<std::string>{"aircraft.mass", "run.v0", "runway", "servo-leakage.present", "servo-leakage.k"});
    const RunSampler sampler(c);
    const Stratum all = campaign_strata(c)[0];
    for (const long run : {0L, 7L}) {
        const std::vector<double> u = uniforms_of(sampler, all, run);
        CHECK(u[1] == RandomStream(99, stream_id("input:run.v0"), static_cast<std::uint64_t>(run)).uniform());
        CHECK(u[4] == RandomStream(99, stream_id("fault:servo-leakage:present"), static_cast<std::uint64_t>(run)).uniform());
        CHECK(u[6] == RandomStream(99, stream_id("fault:servo-leakage:k"), static_cast<std::uint64_t>(run)).uniform());
    }
}

TEST_CASE("lhs and sobol designs: every replicate has one point per stratum in each uncertain draw's marginal",
          "[designs]") {
    for (const std::string design : {"lhs", "sobol"}) {
        INFO("design " << design);
        const long points = 16, replicates = 3;
        const Campaign c = campaign_with("runs = 48\ndesign = \"" + design + "\"\nreplicates = 3\n");
        const RunSampler sampler(c);
        const Stratum all = campaign_strata(c)[0];
        const std::vector<RunDraw> draws = run_draws(c);
        std::vector<std::vector<double>> first_points;
        for (long r = 0; r < replicates; ++r) {
            std::vector<std::vector<double>> u;
            for (long k = 0; k < points; ++k) u.push_back(uniforms_of(sampler, all, r * points + k));
            first_points.push_back(u[0]);
            for (std::size_t i = 0; i < draws.size(); ++i) {
                if (!draws[i].uncertain) continue;
                std::set<long> strata;
                for (long k = 0; k < points; ++k) strata.insert(static_cast<long>(std::floor(u[static_cast<std::size_t>(k)][i] * static_cast<double>(points))));
                CHECK(strata.size() == static_cast<std::size_t>(points));
            }
        }
        CHECK(first_points[0] != first_points[1]);  // the replicates are independent randomisations
        CHECK(first_points[1] != first_points[2]);
    }
}

TEST_CASE("pick-freeze runs: run bN + k holds row k of A (b = 0), of B (b = 1), or A's with draw i from B's (b = 2 + i)",
          "[designs][sensitivity]") {
    const Campaign c = campaign_with("mode = \"sensitivity\"\nbase_samples = 5\n");
    const long n = 5;
    const std::vector<RunDraw> draws = run_draws(c);
    std::vector<std::size_t> uncertain;
    for (std::size_t i = 0; i < draws.size(); ++i)
        if (draws[i].uncertain) uncertain.push_back(i);
    REQUIRE(c.runs == n * static_cast<long>(uncertain.size() + 2));
    const RunSampler sampler(c);
    const Stratum all = campaign_strata(c)[0];
    for (long k = 0; k < n; ++k) {
        const std::vector<double> a = uniforms_of(sampler, all, k), b = uniforms_of(sampler, all, n + k);
        for (const std::size_t i : uncertain) {
            CHECK(a[i] == RandomStream(99, draws[i].stream, static_cast<std::uint64_t>(2 * k)).uniform());
            CHECK(b[i] == RandomStream(99, draws[i].stream, static_cast<std::uint64_t>(2 * k + 1)).uniform());
        }
        for (std::size_t j = 0; j < uncertain.size(); ++j) {
            const std::vector<double> e = uniforms_of(sampler, all, static_cast<long>(2 + j) * n + k);
            for (std::size_t m = 0; m < uncertain.size(); ++m)
                CHECK(e[uncertain[m]] == (m == j ? b[uncertain[m]] : a[uncertain[m]]));
        }
    }
}

TEST_CASE("a replicated design's probability is the Student-t interval over its replicates' frequencies, and "
          "Clopper-Pearson over the pooled runs when they do not differ",
          "[designs][intervals]") {
    const Campaign c = campaign_with("runs = 40\ndesign = \"lhs\"\nreplicates = 4\n");
    const std::vector<Stratum> strata = campaign_strata(c);
    const auto rows_with = [&](const std::vector<int>& events_per_replicate) {
        Rows rows;
        for (long run = 0; run < 40; ++run) {
            Row row{};
            row.run = run;
            row.weight = 1;
            row.overrun = run % 10 < events_per_replicate[static_cast<std::size_t>(run / 10)];
            rows.push_back(row);
        }
        return rows;
    };
    const auto overrun = [](const Row& row) { return row.overrun; };
    const ProbabilityEstimate e = event_probability(c, strata, rows_with({1, 2, 3, 2}), 0.95, overrun, every_combination());
    // Frequencies 0.1, 0.2, 0.3, 0.2: mean 0.2, s = √(0.02/3), t(0.975, 3) = 3.182446305284263.
    const double half = 3.182446305284263 * std::sqrt(0.02 / 3) / 2;
    CHECK(e.probability == Approx(0.2).epsilon(1e-12));
    CHECK(e.ci_low == Approx(0.2 - half).epsilon(1e-9));
    CHECK(e.ci_high == Approx(0.2 + half).epsilon(1e-9));
    CHECK(e.method.find("Student-t over 4 independent lhs replicates") != std::string::npos);

    const ProbabilityEstimate none = event_probability(c, strata, rows_with({0, 0, 0, 0}), 0.95, overrun, every_combination());
    CHECK(none.probability == 0);
    CHECK(none.ci_low == 0);
    CHECK(none.ci_high == Approx(1 - std::pow(0.025, 1.0 / 40)).epsilon(1e-9));
    CHECK(none.method.find("Clopper-Pearson over the pooled runs") != std::string::npos);
}

TEST_CASE("a sensitivity campaign: an input no landing reads has total index exactly 0, the runway condition "
          "dominates, and the summary is the same on 1 and 2 threads",
          "[campaigns][sensitivity]") {
    const TwoRuns runs = run_on_one_and_two_threads("sensitivity-small.toml");
    CHECK(runs.summary[0] == runs.summary[1]);
    CHECK(runs.runs_csv[0] == runs.runs_csv[1]);
    CHECK(runs.report[0].find("id=sensitivity") != std::string::npos);
    CHECK(runs.report[0].find("indices of stop_distance_m, isbs") != std::string::npos);
    const auto j = nlohmann::json::parse(runs.summary[0]);
    CHECK(j["campaign"]["runs"] == 48 * 5);
    const auto& stop = j["configurations"]["isbs"]["sensitivity"]["stop_distance_m"];
    for (const char* input : {"run.v0", "sizing.p_min", "runway"}) {
        INFO(input);
        for (const char* field : {"first", "first_ci", "total", "total_ci"}) CHECK(stop[input].contains(field));
    }
    CHECK(stop["sizing.p_min"]["total"] == 0.0);
    CHECK(stop["sizing.p_min"]["total_ci"][1] == 0.0);
    CHECK(stop["runway"]["total"].get<double>() > 0.5);
    CHECK(stop["runway"]["first"].get<double>() > 0.5);
    CHECK(stop["run.v0"]["total"].get<double>() > 0.0);
    CHECK(j["configurations"]["isbs"]["stop_distance_m"]["n"] == 2 * 48);  // blocks A and B
    CHECK(j["all_criteria_hold"] == true);
}

TEST_CASE("an lhs campaign reports t-intervals over its replicates and the same bytes on 1 and 2 threads",
          "[campaigns][designs]") {
    const TwoRuns runs = run_on_one_and_two_threads("lhs-small.toml");
    CHECK(runs.summary[0] == runs.summary[1]);
    CHECK(runs.runs_csv[0] == runs.runs_csv[1]);
    const auto j = nlohmann::json::parse(runs.summary[0]);
    CHECK(j["campaign"]["design"] == "lhs");
    CHECK(j["campaign"]["replicates"] == 4);
    // The overrun interval, recomputed from runs.csv: each replicate's 16 runs give a
    // frequency, and the four frequencies a Student-t interval.
    std::istringstream csv(runs.runs_csv[0]);
    std::string line;
    std::getline(csv, line);
    std::vector<double> frequencies(4, 0.0);
    while (std::getline(csv, line)) {
        std::vector<std::string> cells;
        std::istringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
        if (cells[2] != "isbs") continue;
        const bool overrun = cells[10] != "1" || std::stod(cells[12]) > 1300;
        frequencies[static_cast<std::size_t>(std::stol(cells[0]) / 16)] += overrun ? 1.0 / 16 : 0.0;
    }
    REQUIRE(frequencies[0] != frequencies[1]);
    const MeanInterval t = mean_interval(frequencies, 0.95);
    const auto& overrun = j["configurations"]["isbs"]["overrun"];
    CHECK(overrun["method"] == "Student-t over 4 independent lhs replicates");
    CHECK(overrun["probability"].get<double>() == Approx(t.mean).epsilon(1e-12));
    CHECK(overrun["ci_low"].get<double>() == Approx(t.low).epsilon(1e-12));
    CHECK(overrun["ci_high"].get<double>() == Approx(t.high).epsilon(1e-12));
}
