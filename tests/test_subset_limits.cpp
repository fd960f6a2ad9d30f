// A subset campaign's limits: one too large for this process's memory is refused up
// front (exit 2, naming samples_per_level) rather than failing with bad_alloc after
// its first levels, and Ctrl-C or SIGTERM stop it with exit 130 and leave no empty
// output folder behind.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "campaign_test_support.h"

namespace {

using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

/// tests/campaigns/subset.toml with N samples per level and at most `levels` levels, written into `dir`.
std::string subset_campaign(const std::string& dir, long samples_per_level, int levels) {
    std::string text = read_text(test_campaign("subset.toml"));
    text = std::regex_replace(text, std::regex("samples_per_level = 400"),
                              "samples_per_level = " + std::to_string(samples_per_level) +
                                  "\nmax_levels = " + std::to_string(levels));
    const std::string path = dir + "/subset.toml";
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST_CASE("subset campaign: one that cannot fit in memory is refused before any landing", "[subset][cli][limits]") {
    const std::string dir = isbs::test::make_temp_dir();
    // The audit's case: 1e8 samples per level and up to 1000 levels (9e10 landings).
    const auto huge = run_isbs("run " + subset_campaign(dir, 100000000, 1000) + " --out huge", dir);
    CHECK(huge.exit_code == 2);
    CHECK_THAT(huge.err, Catch::Contains("subset.toml: campaign.samples_per_level") &&
                             Catch::Contains("of memory and this process may use"));
    CHECK_FALSE(std::filesystem::exists(dir + "/huge"));

    // Under a batch job's 3 GB address-space limit, 4e6 samples in up to 100 levels (some
    // 8 GB at worst) are refused too, where they would have ended in bad_alloc (exit 3).
    const std::string command = "cd '" + dir + "' && ulimit -v 3000000 && '" ISBS_EXECUTABLE "' run " +
                                subset_campaign(dir, 4000000, 100) + " --out limited 2>limited.err";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK_THAT(read_text(dir + "/limited.err"), Catch::Contains("campaign.samples_per_level") &&
                                                    Catch::Contains("this process may use 3.07 GB"));
    CHECK_FALSE(std::filesystem::exists(dir + "/limited"));
}

TEST_CASE("subset campaign: SIGINT and SIGTERM exit 130 and leave no empty folder", "[subset][cli][limits]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string campaign = subset_campaign(dir, 40000, 30);  // level 0 alone: 40,000 landings, many seconds
    for (const char* signal : {"INT", "TERM"}) {
        INFO("SIG" << signal);
        // Signal once the run has said its plan (its handlers are in place by then).
        const std::string err = dir + "/cut.err";
        std::filesystem::remove(err);
        const auto run = run_isbs("run " + campaign + " --out " + dir + "/cut --threads 1 2>" + err + " & pid=$!; " +
                                  "for i in $(seq 3000); do grep -q '^plan:' " + err + " 2>/dev/null && break; " +
                                  "sleep 0.01; done; sleep 0.2; kill -" + signal + " $pid; wait $pid",
                                  dir);
        CHECK(run.exit_code == 130);
        CHECK_THAT(read_text(err), Catch::Contains("interrupted; a subset campaign keeps no checkpoint"));
        CHECK_FALSE(std::filesystem::exists(dir + "/cut"));
    }
}
